#pragma once
#include <ceres/autodiff_cost_function.h>

#include "model/component_kind.h"
#include "util/vec3.h"

namespace cogform {

// The contact angles of an elliptic pair (see EllipticGearMesh), radians: alpha from gear a's
// periapsis to the line of centres towards b, about d_a; beta from b's apoapsis to the line
// towards a, about d_b. Periapsis direction p = cos(phase) u + sin(phase) v in the axis frame.
template <typename T>
void EllipticContactAngles(const T* xa, const T* da, const T* sa, const T* xb, const T* db, const T* sb, T* alpha,
                           T* beta) {
  using std::atan2;
  using std::cos;
  using std::sin;
  T c[3];
  Sub3(xb, xa, c);
  T n = SafeNorm3(c);
  for (int k = 0; k < 3; ++k) c[k] /= n;
  T u[3], v[3], p[3], q[3], w[3];
  PhaseFrame(da, u, v);
  for (int k = 0; k < 3; ++k) p[k] = cos(sa[slot::kPhase]) * u[k] + sin(sa[slot::kPhase]) * v[k];
  Cross3(p, c, w);
  *alpha = atan2(Dot3(w, da), Dot3(p, c));
  PhaseFrame(db, u, v);
  T back[3] = {-c[0], -c[1], -c[2]};
  for (int k = 0; k < 3; ++k) q[k] = -(cos(sb[slot::kPhase]) * u[k] + sin(sb[slot::kPhase]) * v[k]);  // apoapsis
  Cross3(q, back, w);
  *beta = atan2(Dot3(w, db), Dot3(q, back));
}

// TOUCH between two elliptic gears, each turning about a focus (paper Fig. 11d, TAPPING's quick
// tap): identical ellipses (semi-major a, eccentricity e) whose foci are 2a apart roll on each
// other on the line of centres, a's contact at angle alpha from its periapsis meeting b's at beta
// from its apoapsis with tan(beta/2) = -s k tan(alpha/2), k = (1 - e) / (1 + e), s = +1 when the
// axes point the same way (angles about each gear's own axis).
//   r[0..1] = the part of d_b normal to d_a                 (parallel axes)
//   r[2]    = (x_a - x_b) . d_a                              (mm, coplanar)
//   r[3]    = |x_a - x_b| - 2 a_a                            (mm, foci a major axis apart)
//   r[4]    = a_a - a_b                                      (mm, the same ellipse)
//   r[5]    = e_a - e_b
//   r[6]    = (sin(beta/2) cos(alpha/2) + s k cos(beta/2) sin(alpha/2)) * a_a   (mm, in phase)
// blocks: x_a (3), d_a (3), s_a (4: semi_major, thickness, eccentricity, phase), x_b, d_b, s_b
struct EllipticGearMesh {
  template <typename T>
  bool operator()(const T* xa, const T* da, const T* sa, const T* xb, const T* db, const T* sb, T* r) const {
    using std::cos;
    using std::sin;
    PerpendicularPart(da, db, r);
    T q[3];
    Sub3(xa, xb, q);
    r[2] = Dot3(q, da);
    r[3] = SafeNorm3(q) - 2.0 * sa[slot::kSemiMajor];
    r[4] = sa[slot::kSemiMajor] - sb[slot::kSemiMajor];
    r[5] = sa[slot::kEccentricity] - sb[slot::kEccentricity];
    T alpha, beta;
    EllipticContactAngles(xa, da, sa, xb, db, sb, &alpha, &beta);
    T e = sa[slot::kEccentricity], k = (1.0 - e) / (1.0 + e);
    double s = ScalarOf(Dot3(da, db)) < 0 ? -1 : 1;
    r[6] = (sin(beta * 0.5) * cos(alpha * 0.5) + s * k * cos(beta * 0.5) * sin(alpha * 0.5)) * sa[slot::kSemiMajor];
    return true;
  }
  static ceres::CostFunction* Create() {
    return new ceres::AutoDiffCostFunction<EllipticGearMesh, 7, 3, 3, 4, 3, 3, 4>(new EllipticGearMesh);
  }
};

}  // namespace cogform
