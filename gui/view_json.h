// The editor's view in JSON, at the edge where it is written: the camera a saved session keeps
// (its "view") and the window's figures a --report keeps (its "gui").
#pragma once

#include <nlohmann/json.hpp>
#include <optional>

#include "gui/camera.h"
#include "gui/window_figures.h"

namespace cogform::gui {

nlohmann::json CameraPoseToJson(const CameraPose& pose);
// None when the object is not a camera: "target" three numbers, "distance", "yaw", "pitch".
std::optional<CameraPose> CameraPoseFromJson(const nlohmann::json& j);

// A session's "view": {"camera": ...}; and the camera it holds, if any.
nlohmann::json SessionViewToJson(const CameraPose& pose);
std::optional<CameraPose> CameraOfSessionView(const nlohmann::json& view);

nlohmann::json WindowFiguresToJson(const WindowFigures& f);

}  // namespace cogform::gui
