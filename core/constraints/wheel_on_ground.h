#pragma once
#include <ceres/autodiff_cost_function.h>

#include "util/vec3.h"

namespace cogform {

// TOUCH between a wheel and the ground plane: the axle is parallel to the ground and the rim
// rests on it.
//   r[0] = d_w . n                    (dimensionless; n: ground normal)
//   r[1] = (c_w - p_g) . n - R_w      (mm; p_g: a point of the ground, R_w: wheel radius)
// blocks: x_w (3), d_w (3), s_w (4), x_g (3), d_g (3)
struct WheelOnGround {
  template <typename T>
  bool operator()(const T* xw, const T* dw, const T* sw, const T* xg, const T* dg, T* r) const {
    r[0] = Dot3(dw, dg);
    T q[3];
    Sub3(xw, xg, q);
    r[1] = Dot3(q, dg) - sw[0];
    return true;
  }
  static ceres::CostFunction* Create() {
    return new ceres::AutoDiffCostFunction<WheelOnGround, 2, 3, 3, 4, 3, 3>(new WheelOnGround);
  }
};

}  // namespace cogform
