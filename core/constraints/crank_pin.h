#pragma once
#include <ceres/autodiff_cost_function.h>

#include "model/component_kind.h"
#include "util/vec3.h"

namespace cogform {

// FIX of a pin to a driving disk at its crank: the pin stands parallel to the disk's axis at the
// crank radius rho, at the disk's phase phi (the disk's angle, in its axis frame u, v).
//   r[0..2] = x_p - (x_d + rho (cos(phi) u + sin(phi) v))   (mm)
//   r[3..4] = the part of d_p normal to d_d                 (dimensionless, parallel)
// blocks: x_d (3), d_d (3), s_d (4: radius, thickness, crank_radius, phase), x_p (3), d_p (3)
struct CrankPin {
  template <typename T>
  bool operator()(const T* xd, const T* dd, const T* sd, const T* xp, const T* dp, T* r) const {
    T u[3], v[3];
    PerpendicularFrame(dd, u, v);
    using std::cos;
    using std::sin;
    T c = cos(sd[slot::kPhase]), s = sin(sd[slot::kPhase]);
    for (int k = 0; k < 3; ++k) r[k] = xp[k] - (xd[k] + sd[slot::kCrankRadius] * (c * u[k] + s * v[k]));
    PerpendicularPart(dd, dp, r + 3);
    return true;
  }
  static ceres::CostFunction* Create() {
    return new ceres::AutoDiffCostFunction<CrankPin, 5, 3, 3, 4, 3, 3>(new CrankPin);
  }
};

}  // namespace cogform
