#pragma once
#include <ceres/autodiff_cost_function.h>

namespace cogform {

// A user's placement preference (paper Eq. 3), soft, with a priority weight.
//   r = sqrt(w) * (x - x_user)     x: component position (3), mm
struct UserPlacement {
  double target[3];
  double sqrt_weight;
  template <typename T>
  bool operator()(const T* x, T* r) const {
    for (int i = 0; i < 3; ++i) r[i] = (x[i] - target[i]) * sqrt_weight;
    return true;
  }
  static ceres::CostFunction* Create(const double target[3], double sqrt_weight) {
    return new ceres::AutoDiffCostFunction<UserPlacement, 3, 3>(
        new UserPlacement{{target[0], target[1], target[2]}, sqrt_weight});
  }
};

}  // namespace cogform
