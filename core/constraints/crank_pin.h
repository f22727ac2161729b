#pragma once
#include <ceres/autodiff_cost_function.h>

#include "model/component_kind.h"
#include "util/scalar.h"
#include "util/vec3.h"

namespace cogform {

// The point on a driving disk's mid-plane where its crank pin's axis passes: at the crank radius
// rho and the disk's phase phi, in the disk's axis frame u, v.
template <typename T>
void CrankPoint(const T* xd, const T* dd, const T* sd, T* c) {
  T u[3], v[3];
  PhaseFrame(dd, u, v);
  using std::cos;
  using std::sin;
  T cs = cos(sd[slot::kPhase]), sn = sin(sd[slot::kPhase]);
  for (int k = 0; k < 3; ++k) c[k] = xd[k] + sd[slot::kCrankRadius] * (cs * u[k] + sn * v[k]);
}

// FIX of a pin to a driving disk at its crank: the pin stands parallel to the disk's axis through
// its crank point, reaches the disk's mid-plane and sticks out of one face only, as a pressed-in
// pin does (its near end within the disk: a pin through the disk would sweep a ring behind it,
// where the axle's bearing and the other side's parts are).
//   r[0..1] = the part of x_p - crank point normal to d_d                       (mm)
//   r[2..3] = the part of d_p normal to d_d                                     (dimensionless)
//   r[4]    = min(l_p / 2 - |(x_p - x_d) . d_d| - slack, 0)                      (mm, l_p: pin length)
//   r[5]    = min(t_d / 2 - (l_p / 2 - |(x_p - x_d) . d_d|) - slack, 0)          (mm, t_d: disk thickness)
// blocks: x_d (3), d_d (3), s_d (4: radius, thickness, crank_radius, phase), x_p (3), d_p (3), s_p (4)
struct CrankPin {
  double slack;  // the solver's aim inside the hinge, 0 when checking
  template <typename T>
  bool operator()(const T* xd, const T* dd, const T* sd, const T* xp, const T* dp, const T* sp, T* r) const {
    T c[3], q[3], q0[3];
    CrankPoint(xd, dd, sd, c);
    Sub3(xp, c, q);
    PerpendicularPart(dd, q, r);
    PerpendicularPart(dd, dp, r + 2);
    Sub3(xp, xd, q0);
    const T behind = sp[slot::kLength] * 0.5 - Abs(Dot3(q0, dd));  // how far the near end passes the mid-plane
    r[4] = Hinge(behind - T(slack));
    r[5] = Hinge(sd[slot::kLength] * 0.5 - behind - T(slack));
    return true;
  }
  static ceres::CostFunction* Create(double slack) {
    return new ceres::AutoDiffCostFunction<CrankPin, 6, 3, 3, 4, 3, 3, 4>(new CrankPin{slack});
  }
};

}  // namespace cogform
