#include "gui/part_colors.h"

#include <algorithm>

namespace cogform::gui {

bool RefusedTheLastStep(const WorkerView& view, int component) {
  for (const auto& v : view.rejected_by)
    if (std::find(v.components.begin(), v.components.end(), component) != v.components.end()) return true;
  for (const auto& m : view.conflict)
    if (std::find(m.components.begin(), m.components.end(), component) != m.components.end()) return true;
  return false;
}

Eigen::Vector4f PartColor(const WorkerView& view, int i, const PartHighlight& highlight) {
  if (i == highlight.hovered || i == highlight.dragging) return kPointedColor;
  if (RefusedTheLastStep(view, i)) return kRefusingColor;
  if (view.design.UserConstraintOf(i) >= 0) return kHeldColor;
  if (i == highlight.selected) return kSelectedColor;
  switch (view.mechanism->components[i].kind) {
    case ComponentKind::kSpurGear:
    case ComponentKind::kBevelGear:
    case ComponentKind::kEllipticGear: return {0.78f, 0.62f, 0.25f, 1};
    case ComponentKind::kWheel: return {0.25f, 0.25f, 0.27f, 1};
    case ComponentKind::kMotor: return {0.2f, 0.6f, 0.35f, 1};
    case ComponentKind::kPropeller: return {0.85f, 0.35f, 0.55f, 1};
    case ComponentKind::kSteering: return {0.55f, 0.4f, 0.3f, 1};
    default: return {0.62f, 0.64f, 0.68f, 1};
  }
}

}  // namespace cogform::gui
