#pragma once
#include <ceres/dynamic_autodiff_cost_function.h>

#include "util/scalar.h"

namespace cogform {

// An axle is long enough for everything on it, with the gap between neighbours.
//   r = min(L - sum_i w_i - (n - 1) g, 0)     L: axle length, w_i: thicknesses, g: d_gap (mm)
// blocks: s_axle (4), then s_i (4) of each of the n mounted parts
struct AxleCapacity {
  int mounted;
  double gap;
  double slack;  // the solver aims this far inside the bound (see constraint_term.h)
  template <typename T>
  bool operator()(T const* const* blocks, T* r) const {
    T room = blocks[0][1] - T((mounted - 1) * gap);
    for (int i = 0; i < mounted; ++i) room -= blocks[1 + i][1];
    r[0] = Hinge(room - slack);
    return true;
  }
  static ceres::CostFunction* Create(int mounted, double gap, double slack = 0) {
    auto* f = new ceres::DynamicAutoDiffCostFunction<AxleCapacity, 4>(new AxleCapacity{mounted, gap, slack});
    for (int i = 0; i <= mounted; ++i) f->AddParameterBlock(4);
    f->SetNumResiduals(1);
    return f;
  }
};

}  // namespace cogform
