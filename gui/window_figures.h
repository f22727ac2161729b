// What the editor measured of its window, for the --report file next to the design: frame and
// solver step medians, where each component lands on screen, the camera, the last simulation.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "gui/camera.h"
#include "kinematics/forward_simulation.h"

namespace cogform::gui {

struct WindowFigures {
  int frames = 0;
  double frame_ms_median = 0, frame_work_ms_median = 0;
  int drag_frames = 0;
  double drag_frame_ms_median = 0, drag_frame_work_ms_median = 0;
  int solver_drag_steps = 0;
  double solver_drag_step_ms_median = 0;
  int width = 0, height = 0;
  std::vector<std::pair<std::string, Eigen::Vector2d>> component_pixels;  // by component id
  CameraPose camera;
  bool paused = false;
  std::shared_ptr<const SimulationResult> simulation;  // none when the design was not simulated
  std::string message;                                  // the status bar's
};

}  // namespace cogform::gui
