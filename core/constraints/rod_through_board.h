#pragma once
#include <ceres/autodiff_cost_function.h>

#include "model/component_kind.h"
#include "util/scalar.h"
#include "util/vec3.h"

namespace cogform {

// SLIDE of a rod through a split board (a slider joint): the rod runs along the board's normal,
// its line passes through the board's plate inside its rim, and the rod still spans the plate.
//   r[0..1] = the part of d_r normal to d_b                                   (parallel)
//   r[2]    = min(R_b - w_r / 2 - |the part of (x_r - x_b) normal to d_b| + slack, 0)  (mm)
//   r[3]    = min(L_r / 2 - |(x_b - x_r) . d_r| + slack, 0)                    (mm)
// blocks: x_b (3), d_b (3), s_b (4: radius, thickness), x_r (3), d_r (3), s_r (4: length, width)
struct RodThroughBoard {
  double slack;  // the solver's aim inside the hinges, 0 when checking
  template <typename T>
  bool operator()(const T* xb, const T* db, const T* sb, const T* xr, const T* dr, const T* sr, T* r) const {
    PerpendicularPart(db, dr, r);
    T q[3], side[2];
    Sub3(xr, xb, q);
    PerpendicularPart(db, q, side);
    T off = SafeNorm2(side[0], side[1]);
    r[2] = Hinge(sb[slot::kRadius] - sr[slot::kBarWidth] * 0.5 - off - T(slack));
    r[3] = Hinge(sr[slot::kBarLength] * 0.5 - Abs(Dot3(q, dr)) - T(slack));
    return true;
  }
  static ceres::CostFunction* Create(double slack) {
    return new ceres::AutoDiffCostFunction<RodThroughBoard, 4, 3, 3, 4, 3, 3, 4>(new RodThroughBoard{slack});
  }
};

}  // namespace cogform
