// Representative sample locations of a component (paper 5.2.1): each is a ball, a point in the
// component's frame with a radius, both functions of the parameters. Surfaces of wide parts are
// sampled with points (radius 0); slender parts (axles, beams) with a chain of balls along the
// axis, so that a thin part cannot slip between the samples of another.
#pragma once

#include <vector>

#include "model/component_kind.h"
#include "util/vec3.h"

namespace cogform {

// A sample in proxy coordinates: world = x + d * (along * half_length)
//   + (u cos(angle) + v sin(angle)) * (radial * radius); ball radius = ball * radius.
struct SampleCoefficients {
  double along, radial, angle, ball;
};

// density 1 is what the solver uses; the report verifies with a denser set (density 3).
std::vector<SampleCoefficients> MakeSamples(ComponentKind kind, double initial_length_mm,
                                            double initial_radius_mm, int density = 1);

template <typename T>
void SampleWorld(ComponentKind kind, const SampleCoefficients& c, const T x[3], const T d[3],
                 const T s[], T p[3], T* ball_radius) {
  T r, h;
  ProxyDimensions(kind, s, &r, &h);
  T u[3], v[3];
  PerpendicularFrame(d, u, v);
  T ca = T(std::cos(c.angle)) * (c.radial * r), sa = T(std::sin(c.angle)) * (c.radial * r);
  for (int k = 0; k < 3; ++k) p[k] = x[k] + d[k] * (c.along * h) + u[k] * ca + v[k] * sa;
  *ball_radius = r * c.ball;
}

}  // namespace cogform
