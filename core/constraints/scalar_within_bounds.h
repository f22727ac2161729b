#pragma once
#include <ceres/autodiff_cost_function.h>

#include "util/scalar.h"

namespace cogform {

// A template's bounds on one scalar, as two hinges rather than Ceres parameter bounds: Ceres
// clips LM steps at active bounds, which made projections converge linearly (tr_ratio ~0.05
// for dozens of iterations on the gear chain, whose gears sit at their minimum teeth).
//   r[0] = min(s[slot] - lo, 0),  r[1] = min(hi - s[slot], 0)     units of the scalar; block s (4)
struct ScalarWithinBounds {
  int slot;
  double lo, hi;
  double slack;  // the solver aims this far inside the bounds (see constraint_term.h)
  template <typename T>
  bool operator()(const T* s, T* r) const {
    r[0] = Hinge(s[slot] - lo - slack);
    r[1] = Hinge(T(hi) - s[slot] - slack);
    return true;
  }
  static ceres::CostFunction* Create(int slot, double lo, double hi, double slack = 0) {
    return new ceres::AutoDiffCostFunction<ScalarWithinBounds, 2, 4>(new ScalarWithinBounds{slot, lo, hi, slack});
  }
};

}  // namespace cogform
