// Helpers that let one templated function run on doubles and on ceres::Jet alike.
#pragma once

#include <ceres/jet.h>

#include <cmath>

namespace cogform {

inline double ScalarOf(double v) { return v; }
template <typename T, int N>
double ScalarOf(const ceres::Jet<T, N>& v) {
  return v.a;
}

// |v| with a finite derivative at 0: sqrt has an infinite slope there, which turns a Ceres step
// into NaN (see DESIGN.md, "never sqrt(max(0, x))").
template <typename T>
T SafeNorm3(const T v[3]) {
  T sq = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  if (ScalarOf(sq) < 1e-24) return T(0) * sq + T(1e-12);
  return sqrt(sq);
}

template <typename T>
T SafeNorm2(const T& a, const T& b) {
  T sq = a * a + b * b;
  if (ScalarOf(sq) < 1e-24) return T(0) * sq + T(1e-12);
  return sqrt(sq);
}

// The hinge of an inequality c >= 0 as a residual: min(c, 0), C1 once Ceres squares it.
template <typename T>
T Hinge(const T& c) {
  return ScalarOf(c) < 0.0 ? c : T(0) * c;
}

}  // namespace cogform
