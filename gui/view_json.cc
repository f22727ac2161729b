#include "gui/view_json.h"

#include "io/simulation_json.h"

namespace cogform::gui {

nlohmann::json CameraPoseToJson(const CameraPose& p) {
  return {{"target", {p.target.x(), p.target.y(), p.target.z()}}, {"distance", p.distance}, {"yaw", p.yaw}, {"pitch", p.pitch}};
}

std::optional<CameraPose> CameraPoseFromJson(const nlohmann::json& j) {
  if (!j.is_object() || !j.contains("target") || !j["target"].is_array() || j["target"].size() != 3) return std::nullopt;
  for (const char* k : {"distance", "yaw", "pitch"})
    if (!j.contains(k) || !j[k].is_number()) return std::nullopt;
  CameraPose p;
  for (int k = 0; k < 3; ++k) {
    if (!j["target"][k].is_number()) return std::nullopt;
    p.target[k] = j["target"][k].get<double>();
  }
  p.distance = j["distance"].get<double>();
  p.yaw = j["yaw"].get<double>();
  p.pitch = j["pitch"].get<double>();
  return p;
}

nlohmann::json SessionViewToJson(const CameraPose& pose) { return {{"camera", CameraPoseToJson(pose)}}; }

std::optional<CameraPose> CameraOfSessionView(const nlohmann::json& view) {
  if (!view.is_object() || !view.contains("camera")) return std::nullopt;
  return CameraPoseFromJson(view["camera"]);
}

nlohmann::json WindowFiguresToJson(const WindowFigures& f) {
  nlohmann::json pixels = nlohmann::json::object();
  for (const auto& [id, p] : f.component_pixels) pixels[id] = {p.x(), p.y()};
  return {{"frames", f.frames},
          {"frame_ms_median", f.frame_ms_median},
          {"drag_frames", f.drag_frames},
          {"drag_frame_ms_median", f.drag_frame_ms_median},
          {"frame_work_ms_median", f.frame_work_ms_median},
          {"drag_frame_work_ms_median", f.drag_frame_work_ms_median},
          {"solver_drag_steps", f.solver_drag_steps},
          {"solver_drag_step_ms_median", f.solver_drag_step_ms_median},
          {"window", {f.width, f.height}},
          {"component_pixels", pixels},
          {"camera", CameraPoseToJson(f.camera)},
          {"paused", f.paused},
          {"simulation", f.simulation ? SimulationToJson(*f.simulation) : nlohmann::json()},
          {"message", f.message}};
}

}  // namespace cogform::gui
