#pragma once
#include <ceres/autodiff_cost_function.h>

#include "model/component_kind.h"
#include "util/vec3.h"

namespace cogform {

// TOUCH between two spur gears: parallel axes, coplanar, pitch circles tangent, same module.
//   r[0..1] = the part of d_b normal to d_a              (dimensionless, parallel axes)
//   r[2]    = (c_a - c_b) . d_a                          (mm, coplanar)
//   r[3]    = |c_a - c_b| - (R_a + R_b)                  (mm, c: centres, R: pitch radii)
//   r[4]    = (R_a / z_a - R_b / z_b) * 2                (mm, module difference, z: teeth)
// blocks: x_a (3), d_a (3), s_a (4), x_b (3), d_b (3), s_b (4)
struct GearMesh {
  template <typename T>
  bool operator()(const T* xa, const T* da, const T* sa, const T* xb, const T* db, const T* sb,
                  T* r) const {
    PerpendicularPart(da, db, r);
    T q[3];
    Sub3(xa, xb, q);
    r[2] = Dot3(q, da);
    r[3] = SafeNorm3(q) - (sa[slot::kRadius] + sb[slot::kRadius]);
    r[4] = (sa[slot::kRadius] / sa[slot::kTeeth] - sb[slot::kRadius] / sb[slot::kTeeth]) * 2.0;
    return true;
  }
  static ceres::CostFunction* Create() {
    return new ceres::AutoDiffCostFunction<GearMesh, 5, 3, 3, 4, 3, 3, 4>(new GearMesh);
  }
};

}  // namespace cogform
