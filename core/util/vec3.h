// Tiny templated 3-vector operations on raw arrays, for autodiff functors.
#pragma once

#include "util/scalar.h"

namespace cogform {

template <typename T>
T Dot3(const T a[3], const T b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
template <typename T>
void Cross3(const T a[3], const T b[3], T out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}
template <typename T>
void Sub3(const T a[3], const T b[3], T out[3]) {
  for (int k = 0; k < 3; ++k) out[k] = a[k] - b[k];
}
template <typename T>
T Abs(const T& v) {
  return ScalarOf(v) < 0 ? -v : v;
}
template <typename T>
T Max0(const T& v) {
  return ScalarOf(v) > 0 ? v : T(0) * v;
}
template <typename T>
T MaxOf(const T& a, const T& b) {
  return ScalarOf(a) > ScalarOf(b) ? a : b;
}
template <typename T>
T MinOf(const T& a, const T& b) {
  return ScalarOf(a) < ScalarOf(b) ? a : b;
}

// Two unit vectors u, v with (u, v, d) right-handed, for a unit d: the tangent basis of the
// samples and of the axis manifold. The helper axis is world X unless d is close to X: the frame
// jumps only where |d_x| crosses 0.9, far from the axis-aligned poses parts usually take, so
// sample positions stay continuous while solving. Not what a phase is measured in: PhaseFrame.
template <typename T>
void PerpendicularFrame(const T d[3], T u[3], T v[3]) {
  T e[3] = {T(0), T(0), T(0)};
  e[std::abs(ScalarOf(d[0])) > 0.9 ? 1 : 0] = T(1);
  Cross3(d, e, u);
  T n = SafeNorm3(u);
  for (int i = 0; i < 3; ++i) u[i] /= n;
  Cross3(d, u, v);
}

// The axis frame a phase (a crank pin's, a periapsis') is measured in (templates/FORMAT.md): u is
// world down (-Z) made perpendicular to d, v = d x u, (u, v, d) right-handed. It turns with its
// mechanism under any yaw about Z, so a turned linkage keeps its cranks where they were: phase 0
// points down whichever way a horizontal axle points. Down rather than up makes it the samples'
// frame for axles along +y, the templates' usual ones. A near-vertical axis (|d_z| > 0.9) has
// u = d x X (+Y for d = +Z), the samples' frame there too.
template <typename T>
void PhaseFrame(const T d[3], T u[3], T v[3]) {
  if (std::abs(ScalarOf(d[2])) > 0.9) {
    const T x[3] = {T(1), T(0), T(0)};
    Cross3(d, x, u);
  } else {
    // d (d.Z) - Z (d.d): -Z made perpendicular to d, even when d is not quite unit.
    for (int i = 0; i < 3; ++i) u[i] = d[i] * d[2];
    u[2] -= Dot3(d, d);
  }
  T n = SafeNorm3(u);
  for (int i = 0; i < 3; ++i) u[i] /= n;
  Cross3(d, u, v);
}

// Where phase 0 of PhaseFrame lies in PerpendicularFrame (rad): a phase p is at angle
// p + PhaseOffset(d) there, for drawing and fabricating in the samples' frame.
inline double PhaseOffset(const double d[3]) {
  double pu[3], pv[3], u[3], v[3];
  PhaseFrame(d, pu, pv);
  PerpendicularFrame(d, u, v);
  return std::atan2(Dot3(pu, v), Dot3(pu, u));
}

// The part of b perpendicular to the unit axis a, in a's tangent frame (2 numbers). Zero exactly
// when b is parallel to a. Two residuals of full rank, where a x b would give three of rank two
// whose third row vanishes to first order and slows Gauss-Newton down.
template <typename T>
void PerpendicularPart(const T a[3], const T b[3], T out[2]) {
  T u[3], v[3];
  PerpendicularFrame(a, u, v);
  out[0] = Dot3(u, b);
  out[1] = Dot3(v, b);
}

}  // namespace cogform
