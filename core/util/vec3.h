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

// Two unit vectors u, v with (u, v, d) right-handed, for a unit d: u is world up (+Z) made
// perpendicular to d, and v = d x u. A phase (the angle from u towards v, right-handed about d) thus
// turns with its mechanism under any yaw about Z: a crank pin at phase 0 points up, whichever way
// its horizontal axle points. A near-vertical axis (|d_z| > 0.9) has u = d x X instead (+Y for
// d = +Z); the frame jumps only there, far from the poses parts usually take, so samples stay
// continuous while solving.
template <typename T>
void PerpendicularFrame(const T d[3], T u[3], T v[3]) {
  if (std::abs(ScalarOf(d[2])) > 0.9) {
    const T x[3] = {T(1), T(0), T(0)};
    Cross3(d, x, u);
  } else {
    // Z (d.d) - d (d.Z): perpendicular to d even when d is not quite unit.
    for (int i = 0; i < 3; ++i) u[i] = -d[i] * d[2];
    u[2] += Dot3(d, d);
  }
  T n = SafeNorm3(u);
  for (int i = 0; i < 3; ++i) u[i] /= n;
  Cross3(d, u, v);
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
