#include "geometry/surface_samples.h"

#include <algorithm>
#include <cmath>

namespace cogform {

namespace {
SampleCoefficients At(double along, double radial, double angle, double ball) {
  return {along, radial, std::cos(angle), std::sin(angle), ball};
}
bool IsOuterHalf(const SampleCoefficients& c) { return c.radial >= 0.5 - 1e-9; }
}  // namespace

std::vector<SampleCoefficients> MakeSamples(ComponentKind kind, double initial_length_mm,
                                            double initial_radius_mm, int density) {
  std::vector<SampleCoefficients> out;
  const double pi = 3.14159265358979323846;
  if (KindInfo(kind).proxy == ProxyShape::kHalfSpace) return out;
  if (kind == ComponentKind::kAxle || kind == ComponentKind::kSteering || IsLink(kind) || kind == ComponentKind::kPin) {
    // A chain of balls along the axis, spaced by at most 1.5 ball radii (and 3 mm), with room to
    // grow: the length may double while solving.
    double spacing = std::min(3.0, 1.5 * std::max(initial_radius_mm, 0.5));
    int n = std::max(3, static_cast<int>(std::ceil(2 * initial_length_mm / spacing)) * density + 1);
    for (int i = 0; i < n; ++i) out.push_back(At(-1 + 2.0 * i / (n - 1), 0, 0, 1));
    return out;
  }
  // Wide parts: rings on both rims and along the side, and discs on both faces.
  int angles = 12 * density;
  int rings = std::max(2, static_cast<int>(std::ceil(initial_length_mm / std::max(initial_radius_mm, 1.0) * 2))) * density;
  for (int j = 0; j <= rings; ++j) {
    double along = -1 + 2.0 * j / rings;
    for (int a = 0; a < angles; ++a) out.push_back(At(along, 1, 2 * pi * (a + 0.5 * (j % 2)) / angles, 0));
  }
  for (double along : {-1.0, 1.0}) {
    out.push_back(At(along, 0, 0, 0));
    for (int ring = 1; ring < 2 * density + 1; ++ring) {
      double radial = static_cast<double>(ring) / (2 * density + 1);
      int n = 6 * ring;
      for (int a = 0; a < n; ++a) out.push_back(At(along, radial, 2 * pi * a / n, 0));
    }
  }
  return out;
}

bool HasOutsideSamples(ComponentKind kind) {
  return KindInfo(kind).proxy == ProxyShape::kCylinder && kind != ComponentKind::kAxle && kind != ComponentKind::kPin;
}

std::vector<SampleCoefficients> OutsideSamples(ComponentKind kind, double initial_length_mm, double initial_radius_mm,
                                               int density, int free_face) {
  std::vector<SampleCoefficients> out;
  if (!HasOutsideSamples(kind)) return out;
  for (const auto& c : MakeSamples(kind, initial_length_mm, initial_radius_mm, density))
    if (IsOuterHalf(c) || (free_face != 0 && c.along == free_face)) out.push_back(c);
  return out;
}

std::vector<SampleCoefficients> FreeFaceSamples(ComponentKind kind, double initial_length_mm, double initial_radius_mm,
                                                int density, int free_face) {
  std::vector<SampleCoefficients> out;
  if (!HasOutsideSamples(kind) || free_face == 0) return out;
  for (const auto& c : MakeSamples(kind, initial_length_mm, initial_radius_mm, density))
    if (!IsOuterHalf(c) && c.along == free_face) out.push_back(c);
  return out;
}

}  // namespace cogform
