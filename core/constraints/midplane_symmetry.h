#pragma once
#include <ceres/autodiff_cost_function.h>

#include "util/vec3.h"

namespace cogform {

// A part sits on the mid-plane between two others (the steering centred between the front
// wheels).
//   r = (x_s - (x_a + x_b)/2) . (x_b - x_a) / |x_b - x_a|     (mm)
// blocks: x_s (3), x_a (3), x_b (3)
struct MidplaneSymmetry {
  template <typename T>
  bool operator()(const T* xs, const T* xa, const T* xb, T* r) const {
    T ab[3], m[3];
    Sub3(xb, xa, ab);
    for (int i = 0; i < 3; ++i) m[i] = xs[i] - (xa[i] + xb[i]) * 0.5;
    r[0] = Dot3(m, ab) / SafeNorm3(ab);
    return true;
  }
  static ceres::CostFunction* Create() {
    return new ceres::AutoDiffCostFunction<MidplaneSymmetry, 1, 3, 3, 3>(new MidplaneSymmetry);
  }
};

}  // namespace cogform
