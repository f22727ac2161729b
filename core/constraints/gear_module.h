#pragma once
#include <ceres/autodiff_cost_function.h>

#include "model/component_kind.h"

namespace cogform {

// A spur gear's pitch radius follows from its teeth and module.
//   r = R - m z / 2     R: pitch radius (mm), m: module (mm), z: teeth; block s (4)
struct GearModule {
  template <typename T>
  bool operator()(const T* s, T* r) const {
    r[0] = s[slot::kRadius] - s[slot::kModule] * s[slot::kTeeth] * 0.5;
    return true;
  }
  static ceres::CostFunction* Create() {
    return new ceres::AutoDiffCostFunction<GearModule, 1, 4>(new GearModule);
  }
};

}  // namespace cogform
