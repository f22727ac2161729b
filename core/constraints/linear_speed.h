#pragma once
#include <ceres/dynamic_autodiff_cost_function.h>

#include <vector>

#include "model/component_kind.h"

namespace cogform {

// The linear speed of a driven wheel through its gear train (paper Fig. 5). For a train of
// meshing pairs (driver_k, driven_k) from the motor to the wheel,
//   v = R_w * prod_k z_driver_k / z_driven_k        (mm per radian of the motor)
// and the residual is either v - v_target or v - v_other for a second wheel with its own train.
// A wheel's train is a list of indices into the term's blocks (each the s (4) of one part): the
// wheel, then each pair's driver and driven gear. A part appears once among the blocks however
// often the trains name it (an idler drives and is driven; two wheels share the first gears):
// Ceres refuses a block twice in one residual.
struct LinearSpeed {
  std::vector<int> a;  // wheel, then driver and driven of each pair
  std::vector<int> b;  // the second wheel's, empty: compare with target instead
  double target;       // mm per radian, used when b is empty

  template <typename T>
  static T Speed(T const* const* blocks, const std::vector<int>& train) {
    T v = blocks[train[0]][slot::kRadius];
    for (size_t k = 1; k + 1 < train.size(); k += 2) v *= blocks[train[k]][slot::kTeeth] / blocks[train[k + 1]][slot::kTeeth];
    return v;
  }
  template <typename T>
  bool operator()(T const* const* blocks, T* r) const {
    T va = Speed(blocks, a);
    r[0] = b.empty() ? va - T(target) : va - Speed(blocks, b);
    return true;
  }
  // blocks: how many distinct blocks the term has (every index of a and b is below it).
  static ceres::CostFunction* Create(std::vector<int> a, std::vector<int> b, double target, int blocks) {
    auto* f = new ceres::DynamicAutoDiffCostFunction<LinearSpeed, 4>(new LinearSpeed{std::move(a), std::move(b), target});
    for (int i = 0; i < blocks; ++i) f->AddParameterBlock(4);
    f->SetNumResiduals(1);
    return f;
  }
};

}  // namespace cogform
