#include "geometry/containment_check.h"

#include <algorithm>

#include "geometry/surface_samples.h"

namespace cogform {

ContainmentCheck CheckContainment(const MechanismTemplate& t, const TargetShape& shape, const Design& d,
                                  const std::vector<int>* only) {
  ContainmentCheck check;
  double need = t.fabrication.shell_thickness + t.fabrication.min_gap;
  for (size_t i = 0; i < t.components.size(); ++i) {
    const auto& c = t.components[i];
    if (!c.is_inside) continue;
    if (only && std::find(only->begin(), only->end(), static_cast<int>(i)) == only->end()) continue;
    double r, h;
    ProxyDimensions(c.kind, d.parts[i].s, &r, &h);
    double worst = -1e300;
    for (const auto& sc : MakeSamples(c.kind, 2 * h, r, 3)) {
      double p[3], rho;
      SampleWorld(c.kind, sc, d.parts[i].x, d.parts[i].d, d.parts[i].s, p, &rho);
      worst = std::max(worst, shape.exact->SignedDistance(Eigen::Vector3d(p[0], p[1], p[2])) + rho);
    }
    double margin = -worst - need;
    check.margins.push_back({c.id, margin});
    if (margin < check.min_margin_mm) check.min_margin_mm = margin, check.worst_component = c.id;
  }
  check.is_ok = check.min_margin_mm >= 0;
  return check;
}

bool HasOutsideParts(const MechanismTemplate& t) {
  for (const auto& c : t.components)
    if (c.is_outside) return true;
  return false;
}

ContainmentCheck CheckOutside(const MechanismTemplate& t, const TargetShape& shape, const Design& d) {
  ContainmentCheck check;
  for (size_t i = 0; i < t.components.size(); ++i) {
    const auto& c = t.components[i];
    if (!c.is_outside) continue;
    double r, h;
    ProxyDimensions(c.kind, d.parts[i].s, &r, &h);
    double least = 1e300;
    for (const auto& sc : OutsideSamples(c.kind, 2 * h, r, 3)) {
      double p[3], rho;
      SampleWorld(c.kind, sc, d.parts[i].x, d.parts[i].d, d.parts[i].s, p, &rho);
      least = std::min(least, shape.exact->SignedDistance(Eigen::Vector3d(p[0], p[1], p[2])) - rho);
    }
    double margin = least - t.fabrication.min_gap;
    check.margins.push_back({c.id, margin});
    if (margin < check.min_margin_mm) check.min_margin_mm = margin, check.worst_component = c.id;
  }
  check.is_ok = check.min_margin_mm >= 0;
  return check;
}

ContainmentCheck CheckInsideAndOutside(const MechanismTemplate& t, const TargetShape& shape, const Design& d) {
  ContainmentCheck check = CheckContainment(t, shape, d), out = CheckOutside(t, shape, d);
  if (out.min_margin_mm < check.min_margin_mm) check.min_margin_mm = out.min_margin_mm, check.worst_component = out.worst_component;
  check.is_ok = check.is_ok && out.is_ok;
  return check;
}

}  // namespace cogform
