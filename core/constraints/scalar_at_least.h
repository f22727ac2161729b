#pragma once
#include <ceres/autodiff_cost_function.h>

#include "util/scalar.h"

namespace cogform {

// A unary validity bound on one scalar: positive sizes, the minimum teeth count.
//   r = min(s[slot] - minimum, 0)     units of the scalar; block s (4)
struct ScalarAtLeast {
  int slot;
  double minimum;
  double slack;  // the solver aims this far inside the bound (see constraint_term.h)
  template <typename T>
  bool operator()(const T* s, T* r) const {
    r[0] = Hinge(s[slot] - minimum - slack);
    return true;
  }
  static ceres::CostFunction* Create(int slot, double minimum, double slack = 0) {
    return new ceres::AutoDiffCostFunction<ScalarAtLeast, 1, 4>(new ScalarAtLeast{slot, minimum, slack});
  }
};

}  // namespace cogform
