#pragma once
#include <ceres/autodiff_cost_function.h>

#include "model/component_kind.h"

namespace cogform {

// Two parts share the value of one scalar (the free front wheels as large as the driven rear
// ones, so all four turn at one rate and the toy's motion repeats after one wheel turn).
//   r = s_a[k] - s_b[k]     (the scalar's unit: mm, teeth, ...)
// blocks: s_a (4), s_b (4)
struct EqualScalar {
  int slot;
  template <typename T>
  bool operator()(const T* sa, const T* sb, T* r) const {
    r[0] = sa[slot] - sb[slot];
    return true;
  }
  static ceres::CostFunction* Create(int slot) {
    return new ceres::AutoDiffCostFunction<EqualScalar, 1, kScalarCount, kScalarCount>(new EqualScalar{slot});
  }
};

}  // namespace cogform
