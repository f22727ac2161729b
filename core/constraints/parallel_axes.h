#pragma once
#include <ceres/autodiff_cost_function.h>

#include "util/vec3.h"

namespace cogform {

// Two axes are parallel (either sense).
//   r = (u_a . d_b, v_a . d_b)   d: unit axes (3 each), (u_a, v_a): a frame normal to d_a;
//   dimensionless, 2 residuals (the sine of the angle between them, split in two)
struct ParallelAxes {
  template <typename T>
  bool operator()(const T* da, const T* db, T* r) const {
    PerpendicularPart(da, db, r);
    return true;
  }
  static ceres::CostFunction* Create() {
    return new ceres::AutoDiffCostFunction<ParallelAxes, 2, 3, 3>(new ParallelAxes);
  }
};

}  // namespace cogform
