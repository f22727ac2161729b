#include "io/session_file_reader.h"

#include <filesystem>

#include "io/design_json.h"
#include "io/design_reader.h"
#include "io/json_util.h"
#include "io/shape_edit_json.h"
#include "io/template_json.h"

namespace cogform {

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
  const JsonField root(*parsed, path);
  if (!root.is_object() || root["format"].raw() != kSessionFormat)
    return root["format"].Fail(std::string("not a cogform session (expected \"format\": \"") + kSessionFormat + "\")");
  COGFORM_TRY_ASSIGN(const long long version, root["version"].Integer(0, 1000000));
  if (version != kSessionVersion)
    return root["version"].Fail("this build reads session version " + std::to_string(kSessionVersion) + ", not " + std::to_string(version));
  COGFORM_TRY_ASSIGN(const std::string template_ref, root["template"].String());
  COGFORM_TRY_ASSIGN(const std::string shape_ref, root["shape"].String());

  SessionFileContents out;
  out.template_path = Resolve(template_ref, path);
  out.shape_path = Resolve(shape_ref, path);
  SessionOptions& options = out.options;
  const JsonField so = root["shape_options"];
  if (auto ok = so.ObjectIfGiven("expected an object"); !ok) return ok.error();
  if (so.contains("size_mm")) {
    COGFORM_TRY_ASSIGN(options.shape.size_mm, so["size_mm"].Number());
    // 0 is what a session without --shape-size writes: the file's own size. Below it, as for the CLI, is an error.
    if (options.shape.size_mm < 0) return so["size_mm"].Fail("must be positive (or 0: keep the mesh file's own size)");
  }
  if (so.contains("up")) {
    COGFORM_TRY_ASSIGN(const std::string up, so["up"].String());
    auto axis = ParseUpAxis(up);
    if (!axis) return so["up"].Fail("must be \"x\", \"y\", \"z\" or \"auto\"");
    options.shape.up = *axis;
  }
  if (so["yaw_deg"].has_value()) {
    COGFORM_TRY_ASSIGN(options.shape.yaw_deg, so["yaw_deg"].Number());
  }
  if (so["offset"].has_value()) {
    COGFORM_TRY_ASSIGN(options.offset, so["offset"].Vector3());
    options.has_offset = true;
  }
  if (root["segmentation"].has_value()) {
    COGFORM_TRY_ASSIGN(const std::string seg, root["segmentation"].String());
    options.segmentation_path = Resolve(seg, path);
  }
  if (root.contains("shape_edit")) {
    COGFORM_TRY_ASSIGN(out.shape_edit, ParseShapeEdit(root["shape_edit"]));
  }
  if (auto ok = root["design"].Object("a session has a \"design\" object"); !ok) return ok.error();
  out.design = root["design"].raw();
  out.view = root["view"].raw();
  return out;
}

Result<SessionState> ReadSessionState(const SessionFileContents& contents, const std::string& path, const MechanismTemplate& t,
                                      LoadedDesign* as_loaded) {
  const JsonField design(contents.design, path, "design");
  auto loaded = ParseDesignJson(design, t);
  if (!loaded) return loaded.error();
  if (as_loaded) *as_loaded = *loaded;
  auto fabrication = design.contains("fabrication") ? ParseFabrication(design["fabrication"], t.fabrication) : t.fabrication;
  if (!fabrication) return fabrication.error();
  return SessionState{loaded->design, loaded->fixed, *fabrication, contents.shape_edit};
}

}  // namespace cogform
