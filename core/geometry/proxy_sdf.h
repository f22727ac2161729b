// Analytic signed distances (mm, negative inside) to the collision proxies of components:
// capped cylinders, capsules and half-spaces. Templated so that autodiff sees through them.
#pragma once

#include "model/component_kind.h"
#include "util/vec3.h"

namespace cogform {

// Capped cylinder with centre c, unit axis d, radius r and half length h.
template <typename T>
T CylinderDistance(const T p[3], const T c[3], const T d[3], const T& r, const T& h) {
  T q[3];
  Sub3(p, c, q);
  T t = Dot3(q, d);
  T radial[3] = {q[0] - t * d[0], q[1] - t * d[1], q[2] - t * d[2]};
  T a = SafeNorm3(radial) - r;
  T b = Abs(t) - h;
  return MinOf(MaxOf(a, b), T(0) * a) + SafeNorm2(Max0(a), Max0(b));
}

// Capsule: the segment c +- h d swept by a ball of radius r.
template <typename T>
T CapsuleDistance(const T p[3], const T c[3], const T d[3], const T& r, const T& h) {
  T q[3];
  Sub3(p, c, q);
  T t = Dot3(q, d);
  if (ScalarOf(t) > ScalarOf(h)) t = h;
  if (ScalarOf(t) < -ScalarOf(h)) t = -h;
  T w[3] = {q[0] - t * d[0], q[1] - t * d[1], q[2] - t * d[2]};
  return SafeNorm3(w) - r;
}

// Half-space below the plane through c with unit normal d.
template <typename T>
T HalfSpaceDistance(const T p[3], const T c[3], const T d[3]) {
  T q[3];
  Sub3(p, c, q);
  return Dot3(q, d);
}

// The distance to a proxy of the given shape, placed at x along d, with radius r and half length h.
template <typename T>
T ShapeDistance(ProxyShape shape, const T p[3], const T x[3], const T d[3], const T& r, const T& h) {
  switch (shape) {
    case ProxyShape::kHalfSpace:
      return HalfSpaceDistance(p, x, d);
    case ProxyShape::kCapsule:
      return CapsuleDistance(p, x, d, r, h);
    case ProxyShape::kCylinder:
    default:
      return CylinderDistance(p, x, d, r, h);
  }
}

template <typename T>
T ProxyDistance(ComponentKind kind, const T p[3], const T x[3], const T d[3], const T s[]) {
  T r, h;
  ProxyDimensions(kind, s, &r, &h);
  return ShapeDistance(KindInfo(kind).proxy, p, x, d, r, h);
}

// A part's proxy at one state (double), placed once so that many distances and samples share
// its frame and dimensions; the values are those of the templated functions, bit for bit.
struct PlacedProxy {
  ComponentKind kind;
  ProxyShape shape;
  const double* x;
  const double* d;
  double r, h, u[3], v[3];
};

inline PlacedProxy PlaceProxy(ComponentKind kind, const double x[3], const double d[3], const double s[]) {
  PlacedProxy q{kind, KindInfo(kind).proxy, x, d, 0, 0, {}, {}};
  ProxyDimensions(kind, s, &q.r, &q.h);
  PerpendicularFrame(d, q.u, q.v);
  return q;
}

inline double ProxyDistance(const PlacedProxy& q, const double p[3]) { return ShapeDistance(q.shape, p, q.x, q.d, q.r, q.h); }

}  // namespace cogform
