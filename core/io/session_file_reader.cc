#include "io/session_file_reader.h"

#include <filesystem>

#include "io/design_json.h"
#include "io/design_reader.h"
#include "io/json_util.h"
#include "io/shape_edit_json.h"
#include "io/template_json.h"

namespace cogform {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

// A relative reference is relative to the session file's folder.
std::string Resolve(const std::string& reference, const std::string& session_path) {
  fs::path p(reference);
  if (p.is_absolute()) return reference;
  return (fs::path(session_path).parent_path() / p).lexically_normal().string();
}

}  // namespace

Result<SessionFileContents> ParseSessionFile(const std::string& text, const std::string& path) {
  auto parsed = ParseJsonText(text, path);
  if (!parsed) return parsed.error();
  const json& root = *parsed;
  JsonReader r(path);
  if (!root.is_object() || root.value("format", json()) != kSessionFormat)
    return r.Fail("format", std::string("not a cogform session (expected \"format\": \"") + kSessionFormat + "\")");
  auto version = r.Number(root.value("version", json()), "version");
  if (!version) return version.error();
  if (*version != kSessionVersion)
    return r.Fail("version", "this build reads session version " + std::to_string(kSessionVersion) + ", not " +
                                 std::to_string(static_cast<int>(*version)));
  auto template_ref = r.String(root.value("template", json()), "template");
  if (!template_ref) return template_ref.error();
  auto shape_ref = r.String(root.value("shape", json()), "shape");
  if (!shape_ref) return shape_ref.error();

  SessionFileContents out;
  out.template_path = Resolve(*template_ref, path);
  out.shape_path = Resolve(*shape_ref, path);
  SessionOptions& options = out.options;
  const json& so = root.value("shape_options", json::object());
  if (!so.is_object()) return r.Fail("shape_options", "expected an object");
  if (so.contains("size_mm")) {
    auto size = r.Number(so["size_mm"], "shape_options.size_mm");
    if (!size) return size.error();
    options.shape.size_mm = *size;
  }
  if (so.contains("up")) {
    auto up = r.String(so["up"], "shape_options.up");
    if (!up) return up.error();
    auto axis = ParseUpAxis(*up);
    if (!axis) return r.Fail("shape_options.up", "must be \"x\", \"y\", \"z\" or \"auto\"");
    options.shape.up = *axis;
  }
  if (so.contains("yaw_deg") && !so["yaw_deg"].is_null()) {
    auto yaw = r.Number(so["yaw_deg"], "shape_options.yaw_deg");
    if (!yaw) return yaw.error();
    options.shape.yaw_deg = *yaw;
  }
  if (so.contains("offset") && !so["offset"].is_null()) {
    auto offset = r.Vector3(so["offset"], "shape_options.offset");
    if (!offset) return offset.error();
    options.has_offset = true;
    options.offset = *offset;
  }
  if (root.contains("segmentation") && !root["segmentation"].is_null()) {
    auto seg = r.String(root["segmentation"], "segmentation");
    if (!seg) return seg.error();
    options.segmentation_path = Resolve(*seg, path);
  }
  if (root.contains("shape_edit")) {
    auto e = ParseShapeEdit(r, root["shape_edit"], "shape_edit");
    if (!e) return e.error();
    out.shape_edit = *e;
  }
  if (!root.contains("design") || !root["design"].is_object()) return r.Fail("design", "a session has a \"design\" object");
  out.design = root["design"];
  out.view = root.value("view", json());
  return out;
}

Result<SessionState> ReadSessionState(const SessionFileContents& contents, const std::string& path, const MechanismTemplate& t,
                                      LoadedDesign* as_loaded) {
  JsonReader r(path);
  auto loaded = ParseDesignJson(contents.design, path + ": design", t);
  if (!loaded) return loaded.error();
  if (as_loaded) *as_loaded = *loaded;
  auto fabrication = ParseFabrication(r, contents.design.value("fabrication", json::object()), "design.fabrication", t.fabrication);
  if (!fabrication) return fabrication.error();
  return SessionState{loaded->design, loaded->fixed, *fabrication, contents.shape_edit};
}

}  // namespace cogform
