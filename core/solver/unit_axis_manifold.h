// The manifold of unit axis vectors: x + u a + v b, normalised, with (u, v) the tangent frame of
// PerpendicularFrame at x, the same frame the component samples use.
#pragma once

#include <ceres/autodiff_manifold.h>

#include "util/vec3.h"

namespace cogform {

struct UnitAxisPlus {
  template <typename T>
  bool Plus(const T* x, const T* delta, T* y) const {
    T u[3], v[3];
    PerpendicularFrame(x, u, v);
    for (int i = 0; i < 3; ++i) y[i] = x[i] + u[i] * delta[0] + v[i] * delta[1];
    T n = SafeNorm3(y);
    for (int i = 0; i < 3; ++i) y[i] /= n;
    return true;
  }
  template <typename T>
  bool Minus(const T* y, const T* x, T* delta) const {
    T u[3], v[3];
    PerpendicularFrame(x, u, v);
    delta[0] = Dot3(y, u);
    delta[1] = Dot3(y, v);
    return true;
  }
  static ceres::Manifold* Create() { return new ceres::AutoDiffManifold<UnitAxisPlus, 3, 2>(); }
};

}  // namespace cogform
