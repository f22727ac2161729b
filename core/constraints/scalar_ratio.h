#pragma once
#include <ceres/autodiff_cost_function.h>

#include "model/component_kind.h"
#include "util/scalar.h"
#include "util/vec3.h"

namespace cogform {

// One scalar of a part held at a fixed multiple of another's: `equal` (the free front wheels as
// large as the driven rear ones, ratio 1) and `proportional` (a linkage's lengths keep the ratios
// of the template's, so the linkage grows or shrinks as a whole and keeps the shape of its motion).
//   r = s_a[slot_a] - ratio * s_b[slot_b]     (in the unit of slot_a: mm, teeth, ...)
// blocks: s_a (4), s_b (4); or, for two scalars of one part, s_a (4) alone (Ceres refuses a
// block given twice to one residual).
struct ScalarRatio {
  int slot_a, slot_b;
  double ratio;
  template <typename T>
  bool operator()(const T* sa, const T* sb, T* r) const {
    r[0] = sa[slot_a] - ratio * sb[slot_b];
    return true;
  }
  static ceres::CostFunction* Create(int slot_a, int slot_b, double ratio) {
    return new ceres::AutoDiffCostFunction<ScalarRatio, 1, kScalarCount, kScalarCount>(new ScalarRatio{slot_a, slot_b, ratio});
  }
};

struct ScalarRatioWithinPart {
  int slot_a, slot_b;
  double ratio;
  template <typename T>
  bool operator()(const T* s, T* r) const {
    return ScalarRatio{slot_a, slot_b, ratio}(s, s, r);
  }
  static ceres::CostFunction* Create(int slot_a, int slot_b, double ratio) {
    return new ceres::AutoDiffCostFunction<ScalarRatioWithinPart, 1, kScalarCount>(
        new ScalarRatioWithinPart{slot_a, slot_b, ratio});
  }
};

// The distance of b's position from a's axis line held at a fixed multiple of a scalar: the ground
// link of a linkage in a `proportional` group (the crank axle to the rocker's pivot), so that the
// linkage scales with its lengths and keeps its motion.
//   r = |(x_b - x_a) - ((x_b - x_a) . d_a) d_a| - ratio * s_c[slot]     (mm; d_a unit)
// blocks: x_a (3), d_a (3), x_b (3), s_c (4)
struct AxisDistanceRatio {
  int slot;
  double ratio;
  template <typename T>
  bool operator()(const T* xa, const T* da, const T* xb, const T* sc, T* r) const {
    T q[3], perp[3];
    Sub3(xb, xa, q);
    const T along = Dot3(q, da);
    for (int k = 0; k < 3; ++k) perp[k] = q[k] - along * da[k];
    r[0] = SafeNorm3(perp) - ratio * sc[slot];
    return true;
  }
  static ceres::CostFunction* Create(int slot, double ratio) {
    return new ceres::AutoDiffCostFunction<AxisDistanceRatio, 1, 3, 3, 3, kScalarCount>(new AxisDistanceRatio{slot, ratio});
  }
};

}  // namespace cogform
