#pragma once
#include <ceres/autodiff_cost_function.h>

#include "util/vec3.h"

namespace cogform {

// Two axes are perpendicular.
//   r = d_a . d_b   d: unit axes (3 each), dimensionless, 1 residual
struct PerpendicularAxes {
  template <typename T>
  bool operator()(const T* da, const T* db, T* r) const {
    r[0] = Dot3(da, db);
    return true;
  }
  static ceres::CostFunction* Create() {
    return new ceres::AutoDiffCostFunction<PerpendicularAxes, 1, 3, 3>(new PerpendicularAxes);
  }
};

}  // namespace cogform
