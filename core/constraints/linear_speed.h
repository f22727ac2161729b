#pragma once
#include <ceres/dynamic_autodiff_cost_function.h>

#include <vector>

#include "model/component_kind.h"

namespace cogform {

// The linear speed of a driven wheel through its gear train (paper Fig. 5). For a train of
// meshing pairs (driver_k, driven_k) from the motor to the wheel,
//   v = R_w * prod_k z_driver_k / z_driven_k        (mm per radian of the motor)
// and the residual is either v - v_target or v - v_other for a second wheel with its own train.
//   blocks: s_w (4), then s (4) of each gear of the train in pair order; for the comparison
//   form the second wheel's blocks follow the same way.
struct LinearSpeed {
  int pairs_a;
  int pairs_b;      // -1: compare with target instead of a second wheel
  double target;    // mm per radian, used when pairs_b < 0

  template <typename T>
  static T Speed(T const* const* blocks, int pairs) {
    T v = blocks[0][slot::kRadius];
    for (int k = 0; k < pairs; ++k) v *= blocks[1 + 2 * k][slot::kTeeth] / blocks[2 + 2 * k][slot::kTeeth];
    return v;
  }
  template <typename T>
  bool operator()(T const* const* blocks, T* r) const {
    T va = Speed(blocks, pairs_a);
    r[0] = pairs_b < 0 ? va - T(target) : va - Speed(blocks + 1 + 2 * pairs_a, pairs_b);
    return true;
  }
  static ceres::CostFunction* Create(int pairs_a, int pairs_b, double target) {
    auto* f = new ceres::DynamicAutoDiffCostFunction<LinearSpeed, 4>(new LinearSpeed{pairs_a, pairs_b, target});
    int blocks = 1 + 2 * pairs_a + (pairs_b < 0 ? 0 : 1 + 2 * pairs_b);
    for (int i = 0; i < blocks; ++i) f->AddParameterBlock(4);
    f->SetNumResiduals(1);
    return f;
  }
};

}  // namespace cogform
