// Representative sample locations of a component (paper 5.2.1): each is a ball, a point in the
// component's frame with a radius, both functions of the parameters. Surfaces of wide parts are
// sampled with points (radius 0); slender parts (axles, beams) with a chain of balls along the
// axis, so that a thin part cannot slip between the samples of another.
#pragma once

#include <vector>

#include "geometry/proxy_sdf.h"
#include "model/component_kind.h"
#include "util/vec3.h"

namespace cogform {

// A sample in proxy coordinates: world = x + d * (along * half_length)
//   + (u cos(angle) + v sin(angle)) * (radial * radius); ball radius = ball * radius.
// The angle is kept as its cosine and sine: samples are placed many times per solver step.
struct SampleCoefficients {
  double along, radial, cos_angle, sin_angle, ball;
};

// density 1 is what the solver uses; the report verifies with a denser set (density 3).
std::vector<SampleCoefficients> MakeSamples(ComponentKind kind, double initial_length_mm,
                                            double initial_radius_mm, int density = 1);

// The samples of a part kept outside the shape: those of its outer half (at half its radius from
// its axis or farther), where it is attached being within the inner half; and with free_face
// (+1 or -1, FreeFace in model/design.h) the whole of that face, which nothing is attached to: a
// propeller flush with the top of its shaft whose hub sat in the shape would have its turn cut
// through the shape there and leave what lies over the hub loose. Slender parts have none.
std::vector<SampleCoefficients> OutsideSamples(ComponentKind kind, double initial_length_mm, double initial_radius_mm,
                                               int density = 1, int free_face = 0);
// Of those, the ones free_face adds: its inner half (none when free_face is 0).
std::vector<SampleCoefficients> FreeFaceSamples(ComponentKind kind, double initial_length_mm, double initial_radius_mm,
                                                int density, int free_face);
bool HasOutsideSamples(ComponentKind kind);

// A sample of a part at x along d, with frame u, v, radius r and half length h.
template <typename T>
void SampleAt(const SampleCoefficients& c, const T x[3], const T d[3], const T u[3], const T v[3], const T& r,
              const T& h, T p[3], T* ball_radius) {
  T ca = T(c.cos_angle) * (c.radial * r), sa = T(c.sin_angle) * (c.radial * r);
  for (int k = 0; k < 3; ++k) p[k] = x[k] + d[k] * (c.along * h) + u[k] * ca + v[k] * sa;
  *ball_radius = r * c.ball;
}

template <typename T>
void SampleWorld(ComponentKind kind, const SampleCoefficients& c, const T x[3], const T d[3],
                 const T s[], T p[3], T* ball_radius) {
  T r, h;
  ProxyDimensions(kind, s, &r, &h);
  T u[3], v[3];
  PerpendicularFrame(d, u, v);
  SampleAt(c, x, d, u, v, r, h, p, ball_radius);
}

// The same for a part placed once (double): its frame and dimensions are shared by its samples.
inline void SampleWorld(const PlacedProxy& q, const SampleCoefficients& c, double p[3], double* ball_radius) {
  SampleAt(c, q.x, q.d, q.u, q.v, q.r, q.h, p, ball_radius);
}

}  // namespace cogform
