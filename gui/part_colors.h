// The colour of each component in the viewport: what the user points at, what refused the last
// step, what is held by a user constraint, what is selected, and otherwise its kind.
#pragma once

#include <Eigen/Core>

#include "gui/solver_worker.h"

namespace cogform::gui {

struct PartHighlight {
  int hovered = -1, dragging = -1, selected = -1;
};

inline const Eigen::Vector4f kPointedColor{0.9f, 0.12f, 0.1f, 1};
inline const Eigen::Vector4f kRefusingColor{1.0f, 0.55f, 0.0f, 1};  // orange
inline const Eigen::Vector4f kHeldColor{0.12f, 0.35f, 0.95f, 1};
inline const Eigen::Vector4f kSelectedColor{0.95f, 0.8f, 0.1f, 1};

// True when the component is one of a hard constraint that refused the last step.
bool RefusedTheLastStep(const WorkerView& view, int component);

Eigen::Vector4f PartColor(const WorkerView& view, int component, const PartHighlight& highlight);

}  // namespace cogform::gui
