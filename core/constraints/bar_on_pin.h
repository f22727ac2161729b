#pragma once
#include <ceres/autodiff_cost_function.h>

#include "model/component_kind.h"
#include "util/scalar.h"
#include "util/vec3.h"

namespace cogform {

// FIX of a bar's end to a pin (a pin joint of a planar linkage): the end e = x_b + k L/2 d_b
// (k = +1 or -1) lies on the pin's axis, within the pin's length, and the bar turns in the plane
// normal to the pin.
//   r[0..1] = the part of (e - x_p) normal to d_p, in d_p's frame            (mm)
//   r[2]    = d_b . d_p                                                      (dimensionless)
//   r[3]    = min(l_p / 2 - |(e - x_p) . d_p| + slack, 0)                     (mm, l_p: pin length)
// blocks: x_p (3), d_p (3), s_p (4), x_b (3), d_b (3), s_b (4)
struct BarOnPin {
  double end;    // +1 or -1
  double slack;  // the solver's aim inside the hinge, 0 when checking
  template <typename T>
  bool operator()(const T* xp, const T* dp, const T* sp, const T* xb, const T* db, const T* sb, T* r) const {
    T e[3], q[3];
    for (int k = 0; k < 3; ++k) e[k] = xb[k] + db[k] * (end * sb[slot::kBarLength] * 0.5);
    Sub3(e, xp, q);
    PerpendicularPart(dp, q, r);
    r[2] = Dot3(db, dp);
    r[3] = Hinge(sp[slot::kLength] * 0.5 - Abs(Dot3(q, dp)) - T(slack));
    return true;
  }
  static ceres::CostFunction* Create(double end, double slack) {
    return new ceres::AutoDiffCostFunction<BarOnPin, 4, 3, 3, 4, 3, 3, 4>(new BarOnPin{end, slack});
  }
};

}  // namespace cogform
