#pragma once
#include <ceres/autodiff_cost_function.h>

#include "util/vec3.h"

namespace cogform {

// Two axes are parallel (either sense).
//   r = d_a x d_b   d: unit axes (3 each), dimensionless, 3 residuals
struct ParallelAxes {
  template <typename T>
  bool operator()(const T* da, const T* db, T* r) const {
    Cross3(da, db, r);
    return true;
  }
  static ceres::CostFunction* Create() {
    return new ceres::AutoDiffCostFunction<ParallelAxes, 3, 3, 3>(new ParallelAxes);
  }
};

}  // namespace cogform
