#include "io/session_file.h"

#include <cmath>
#include <filesystem>

#include "io/design_json.h"
#include "io/design_reader.h"
#include "io/shape_edit_json.h"
#include "io/template_json.h"

namespace cogform {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

constexpr const char* kFormat = "cogform-session";
constexpr int kVersion = 1;

std::string Absolute(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::absolute(path, ec);
  return ec ? path : p.lexically_normal().string();
}

// A relative reference is relative to the session file's folder.
std::string Resolve(const std::string& reference, const std::string& session_path) {
  fs::path p(reference);
  if (p.is_absolute()) return reference;
  return (fs::path(session_path).parent_path() / p).lexically_normal().string();
}


}  // namespace

json SessionToJson(const Session& session, const json& view) {
  const SessionOptions& o = session.options();
  // The axis the shape stands on (what "auto" chose), so the design reopens in the same frame.
  json shape_options = {{"size_mm", o.shape.size_mm}, {"up", UpAxisName(session.shape().up)}};
  shape_options["yaw_deg"] = std::isnan(o.shape.yaw_deg) ? json() : json(o.shape.yaw_deg);
  shape_options["offset"] = o.has_offset ? json::array({o.offset.x(), o.offset.y(), o.offset.z()}) : json();
  json root = {{"format", kFormat},
               {"version", kVersion},
               {"template", Absolute(session.mechanism().source)},
               {"shape", Absolute(session.shape().source)},
               {"shape_options", shape_options},
               {"shape_edit", ShapeEditToJson(session.shape_edit())},
               {"design", DesignStateToJson(session)}};
  root["segmentation"] = o.segmentation_path.empty() ? json() : json(Absolute(o.segmentation_path));
  root["view"] = view;
  return root;
}

Status SaveSessionFile(const std::string& path, const Session& session, const json& view) {
  return WriteFileAtomically(path, SessionToJson(session, view).dump(2) + "\n");
}

Result<std::unique_ptr<Session>> OpenSessionFile(const std::string& path, json* view,
                                                 std::shared_ptr<const SdfGridStore> store) {
  auto parsed = ReadJsonFile(path);
  if (!parsed) return parsed.error();
  const json& root = *parsed;
  JsonReader r(path);
  if (!root.is_object() || root.value("format", json()) != kFormat)
    return r.Fail("format", std::string("not a cogform session (expected \"format\": \"") + kFormat + "\")");
  auto version = r.Number(root.value("version", json()), "version");
  if (!version) return version.error();
  if (*version != kVersion)
    return r.Fail("version", "this build reads session version " + std::to_string(kVersion) + ", not " +
                                 std::to_string(static_cast<int>(*version)));
  auto template_ref = r.String(root.value("template", json()), "template");
  if (!template_ref) return template_ref.error();
  auto shape_ref = r.String(root.value("shape", json()), "shape");
  if (!shape_ref) return shape_ref.error();

  SessionOptions options;
  options.shape.grid.store = std::move(store);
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
  ShapeEdit edit;
  if (root.contains("shape_edit")) {
    auto e = ParseShapeEdit(r, root["shape_edit"], "shape_edit");
    if (!e) return e.error();
    edit = *e;
  }
  if (!root.contains("design") || !root["design"].is_object()) return r.Fail("design", "a session has a \"design\" object");

  auto session = Session::Open(Resolve(*template_ref, path), Resolve(*shape_ref, path), options);
  if (!session) return MakeError(path + ": " + session.error().message);
  const MechanismTemplate& t = (*session)->mechanism();
  auto loaded = ParseDesignJson(root["design"], path + ": design", t);
  if (!loaded) return loaded.error();
  auto placed = CheckShapePlacement(path, *loaded, (*session)->shape());
  if (!placed) return placed.error();
  auto fabrication = ParseFabrication(r, root["design"].value("fabrication", json::object()), "design.fabrication", t.fabrication);
  if (!fabrication) return fabrication.error();

  SessionState state{loaded->design, loaded->fixed, *fabrication, edit};
  auto restored = (*session)->RestoreSnapshot(state);
  if (!restored) return MakeError(path + ": " + restored.error().message);
  // A hand-edited file may hold a state that breaks the mechanism: repair it or refuse it, never
  // show it as solved.
  auto repaired = (*session)->RepairOrRefuse("the saved design");
  if (!repaired) return MakeError(path + ": " + repaired.error().message);
  if (view) *view = root.value("view", json());
  return std::move(*session);
}

}  // namespace cogform
