#pragma once
#include <ceres/autodiff_cost_function.h>

#include "util/vec3.h"

namespace cogform {

// A part mounted on an axle sits flush with one end of it (a wheel at the end of its axle).
//   r = (x_b - x_a) . d_a - side * (L_a/2 - w_b/2)     side = +-1, L: axle length, w: thickness (mm)
// blocks: x_a (3), d_a (3), s_a (4), x_b (3), s_b (4)
struct AtAxleEnd {
  double side;
  template <typename T>
  bool operator()(const T* xa, const T* da, const T* sa, const T* xb, const T* sb, T* r) const {
    T q[3];
    Sub3(xb, xa, q);
    r[0] = Dot3(q, da) - side * (sa[1] * 0.5 - sb[1] * 0.5);
    return true;
  }
  static ceres::CostFunction* Create(double side) {
    return new ceres::AutoDiffCostFunction<AtAxleEnd, 1, 3, 3, 4, 3, 4>(new AtAxleEnd{side});
  }
};

}  // namespace cogform
