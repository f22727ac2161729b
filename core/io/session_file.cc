#include "io/session_file.h"

#include <cmath>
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

std::string Absolute(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::absolute(path, ec);
  return ec ? path : p.lexically_normal().string();
}


}  // namespace

json SessionToJson(const Session& session, const json& view) {
  const SessionOptions& o = session.options();
  // The axis the shape stands on (what "auto" chose), so the design reopens in the same frame.
  json shape_options = {{"size_mm", o.shape.size_mm}, {"up", UpAxisName(session.shape().up)}};
  shape_options["yaw_deg"] = std::isnan(o.shape.yaw_deg) ? json() : json(o.shape.yaw_deg);
  shape_options["offset"] = o.has_offset ? json::array({o.offset.x(), o.offset.y(), o.offset.z()}) : json();
  json root = {{"format", kSessionFormat},
               {"version", kSessionVersion},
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
  auto text = ReadTextFile(path);
  if (!text) return text.error();
  auto contents = ParseSessionFile(*text, path);
  if (!contents) return contents.error();
  SessionOptions options = contents->options;
  options.shape.grid.store = std::move(store);

  auto session = Session::Open(contents->template_path, contents->shape_path, options);
  if (!session) return MakeError(path + ": " + session.error().message);
  const MechanismTemplate& t = (*session)->mechanism();
  LoadedDesign loaded;
  auto state = ReadSessionState(*contents, path, t, &loaded);
  if (!state) return state.error();
  auto placed = CheckShapePlacement(path, loaded, (*session)->shape());
  if (!placed) return placed.error();
  auto restored = (*session)->RestoreSnapshot(*state);
  if (!restored) return MakeError(path + ": " + restored.error().message);
  // The saved shape edit's own distance field, before anything is judged in it.
  (*session)->RefineShape(true);
  // A hand-edited file may hold a state that breaks the mechanism: repair it or refuse it, never
  // show it as solved.
  auto repaired = (*session)->RepairOrRefuse("the saved design");
  if (!repaired) return MakeError(path + ": " + repaired.error().message);
  if (view) *view = contents->view;
  return std::move(*session);
}

}  // namespace cogform
