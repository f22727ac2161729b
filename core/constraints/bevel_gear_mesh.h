#pragma once
#include <ceres/autodiff_cost_function.h>

#include "model/component_kind.h"
#include "util/vec3.h"

namespace cogform {

// TOUCH between two bevel gears on shafts at right angles (paper Fig. 11, TAPPING and ROTORS).
// Each gear's axis d points from the gear towards the apex of its pitch cone, and its centre x
// is the centre of the pitch circle of radius R (at the middle of the face). For a 90-degree
// pair the pitch cones share their apex when each centre lies the other's pitch radius short of
// it (tan delta_a = z_a / z_b = R_a / R_b):
//   r[0..2] = (x_a + R_b d_a) - (x_b + R_a d_b)   (mm, the apexes meet)
//   r[3]    = d_a . d_b                            (dimensionless, shafts at right angles)
//   r[4]    = (R_a / z_a - R_b / z_b) * 2          (mm, module difference, z: teeth)
// blocks: x_a (3), d_a (3), s_a (4), x_b (3), d_b (3), s_b (4)
struct BevelGearMesh {
  template <typename T>
  bool operator()(const T* xa, const T* da, const T* sa, const T* xb, const T* db, const T* sb, T* r) const {
    for (int k = 0; k < 3; ++k)
      r[k] = (xa[k] + sb[slot::kRadius] * da[k]) - (xb[k] + sa[slot::kRadius] * db[k]);
    r[3] = Dot3(da, db);
    r[4] = (sa[slot::kRadius] / sa[slot::kTeeth] - sb[slot::kRadius] / sb[slot::kTeeth]) * 2.0;
    return true;
  }
  static ceres::CostFunction* Create() {
    return new ceres::AutoDiffCostFunction<BevelGearMesh, 5, 3, 3, 4, 3, 3, 4>(new BevelGearMesh);
  }
};

}  // namespace cogform
