#include "solver/drag_continuation.h"

#include <algorithm>
#include <cmath>

namespace cogform {

void DragContinuation::Remember(int component, const std::vector<ComponentState>& before,
                                const std::vector<ComponentState>& after) {
  component_ = component;
  before_ = before;
  after_ = after;
}

double DragContinuation::ShareFor(int component, const Eigen::Vector3d& displacement,
                                  const std::vector<ComponentState>& current) const {
  if (component != component_ || !SameStates(after_, current)) return 0;
  Eigen::Vector3d moved;  // the dragged part's displacement in that step
  for (int k = 0; k < 3; ++k) moved[k] = after_[component].x[k] - before_[component].x[k];
  const double moved_squared = moved.squaredNorm();
  if (!(moved_squared > 0)) return 0;
  const double share = displacement.dot(moved) / moved_squared;
  return std::isfinite(share) ? std::clamp(share, 0.0, 1.0) : 0.0;
}

void DragContinuation::Continue(double share, const std::vector<ComponentSpec>& components,
                                std::vector<ComponentState>* parts) const {
  if (!(share > 0) || parts->size() != after_.size()) return;
  for (size_t i = 0; i < parts->size(); ++i) {
    ComponentState& p = (*parts)[i];
    const ComponentState &a = before_[i], &b = after_[i];
    double axis[3], norm = 0;
    for (int k = 0; k < 3; ++k) {
      p.x[k] += share * (b.x[k] - a.x[k]);
      axis[k] = p.d[k] + share * (b.d[k] - a.d[k]);
      norm += axis[k] * axis[k];
    }
    norm = std::sqrt(norm);
    if (norm > 1e-9)  // an axis turning through half a circle in one step keeps where it was
      for (int k = 0; k < 3; ++k) p.d[k] = axis[k] / norm;
    const ComponentSpec& c = components[i];
    for (int k = 0; k < kScalarCount; ++k)
      if (!c.bounds[k].is_fixed()) p.s[k] = std::clamp(p.s[k] + share * (b.s[k] - a.s[k]), c.bounds[k].lo, c.bounds[k].hi);
  }
}

}  // namespace cogform
