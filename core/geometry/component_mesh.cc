#include "geometry/component_mesh.h"

#include <algorithm>
#include <cmath>

#include "util/vec3.h"

namespace cogform {
namespace {

// A prism along d through centre: profile is a closed polygon in the (u, v) plane, counter-
// clockwise seen from +d; caps are fans around the centre, which suits the star-shaped profiles
// used here.
Mesh Prism(const std::vector<Eigen::Vector2d>& profile, const Eigen::Vector3d& centre, const Eigen::Vector3d& d,
           double length, double spin = 0) {
  double u[3], v[3], dd[3] = {d.x(), d.y(), d.z()};
  PerpendicularFrame(dd, u, v);
  Eigen::Vector3d U0(u[0], u[1], u[2]), V0(v[0], v[1], v[2]);
  Eigen::Vector3d U = std::cos(spin) * U0 + std::sin(spin) * V0, V = -std::sin(spin) * U0 + std::cos(spin) * V0;
  Mesh m;
  int n = static_cast<int>(profile.size());
  for (int side = 0; side < 2; ++side) {
    Eigen::Vector3d c = centre + (side ? 0.5 : -0.5) * length * d;
    for (const auto& p : profile) m.vertices.push_back(c + p.x() * U + p.y() * V);
    m.vertices.push_back(c);
  }
  int top = n + 1, bottom_centre = n, top_centre = 2 * n + 1;
  for (int i = 0; i < n; ++i) {
    int j = (i + 1) % n;
    m.triangles.push_back({i, j, top + j});
    m.triangles.push_back({i, top + j, top + i});
    m.triangles.push_back({bottom_centre, j, i});
    m.triangles.push_back({top_centre, top + i, top + j});
  }
  return m;
}

std::vector<Eigen::Vector2d> Circle(double r, int segments) {
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i < segments; ++i) {
    double a = 2 * M_PI * i / segments;
    p.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return p;
}

// Trapezoidal teeth between the root circle (pitch - 1.25 m) and the tip circle (pitch + m).
std::vector<Eigen::Vector2d> GearProfile(double pitch, double module, double teeth) {
  int z = std::max(3, static_cast<int>(std::lround(teeth)));
  double root = std::max(0.2 * pitch, pitch - 1.25 * module), tip = pitch + module;
  std::vector<Eigen::Vector2d> p;
  double pitch_angle = 2 * M_PI / z;
  const double fractions[4] = {0.0, 0.15, 0.35, 0.5};  // root, flank up, tip land, flank down
  for (int i = 0; i < z; ++i) {
    double a0 = i * pitch_angle;
    double radii[4] = {root, tip, tip, root};
    for (int k = 0; k < 4; ++k) {
      double a = a0 + fractions[k] * pitch_angle;
      p.emplace_back(radii[k] * std::cos(a), radii[k] * std::sin(a));
    }
  }
  return p;
}

}  // namespace

Mesh ComponentMesh(ComponentKind kind, const ComponentState& state, int segments, double spin) {
  Eigen::Vector3d x(state.x[0], state.x[1], state.x[2]), d(state.d[0], state.d[1], state.d[2]);
  if (d.norm() < 1e-12) d = Eigen::Vector3d::UnitZ();
  d.normalize();
  const double* s = state.s;
  switch (kind) {
    case ComponentKind::kGroundPlane:
      return {};
    case ComponentKind::kSpurGear:
    case ComponentKind::kBevelGear:  // drawn as its middle section's toothed prism
      return Prism(GearProfile(s[slot::kRadius], s[slot::kModule], s[slot::kTeeth]), x, d, s[slot::kLength], spin);
    case ComponentKind::kEllipticGear: {
      // The pitch ellipse about its focus (the centre of rotation), periapsis at the phase.
      double a = s[slot::kSemiMajor], e = s[slot::kEccentricity], phase = s[slot::kPhase] + PhaseOffset(state.d);
      std::vector<Eigen::Vector2d> outline;
      for (int i = 0; i < 2 * segments; ++i) {
        double q = M_PI * i / segments, r = a * (1 - e * e) / (1 + e * std::cos(q - phase));
        outline.emplace_back(r * std::cos(q), r * std::sin(q));
      }
      return Prism(outline, x, d, s[slot::kLength], spin);
    }
    case ComponentKind::kPropeller: {
      // Two blades: a star-shaped outline, wide at the tips, so the fan caps stay inside it.
      std::vector<Eigen::Vector2d> blades;
      for (int i = 0; i < 2 * segments; ++i) {
        double a = M_PI * i / segments, lobe = std::pow(std::abs(std::cos(a)), 6);
        double r = s[slot::kRadius] * (0.12 + 0.88 * lobe);
        blades.emplace_back(r * std::cos(a), r * std::sin(a));
      }
      return Prism(blades, x, d, s[slot::kLength], spin);
    }
    case ComponentKind::kRod:
      return Prism(Circle(0.5 * s[slot::kBarWidth], segments), x, d, s[slot::kBarLength], spin);
    case ComponentKind::kSteering:
    case ComponentKind::kBar: {
      double w = 0.5 * s[slot::kBeamWidth];
      return Prism({{-w, -w}, {w, -w}, {w, w}, {-w, w}}, x, d, s[slot::kBeamLength]);
    }
    default:
      return Prism(Circle(s[slot::kRadius], segments), x, d, s[slot::kLength], spin);
  }
}

bool RayHitsMesh(const Mesh& mesh, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double* t_hit) {
  double best = 1e300, t;
  for (const auto& tri : mesh.triangles)
    if (RayCrossesTriangle(origin, direction, mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]], &t))
      best = std::min(best, t);
  if (best == 1e300) return false;
  *t_hit = best;
  return true;
}

}  // namespace cogform
