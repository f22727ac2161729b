#include "geometry/containment_check.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cogform {

namespace {

// What an inside part is checked at: a sample set as dense as its proxy's size asks.
std::vector<SampleCoefficients> InsideSamples(const ComponentSpec& c, const ComponentState& state) {
  double r, h;
  ProxyDimensions(c.kind, state.s, &r, &h);
  return MakeSamples(c.kind, 2 * h, r, 3);
}

}  // namespace

ContainmentCheck CheckContainment(const MechanismTemplate& t, const TargetShape& shape, const Design& d,
                                  const std::vector<int>* only) {
  ContainmentCheck check;
  double need = t.fabrication.shell_thickness + t.fabrication.min_gap;
  for (size_t i = 0; i < t.components.size(); ++i) {
    const auto& c = t.components[i];
    if (!c.is_inside) continue;
    if (only && std::find(only->begin(), only->end(), static_cast<int>(i)) == only->end()) continue;
    double worst = -1e300;
    for (const auto& sc : InsideSamples(c, d.parts[i])) {
      double p[3], rho;
      SampleWorld(c.kind, sc, d.parts[i].x, d.parts[i].d, d.parts[i].s, p, &rho);
      worst = std::max(worst, ExactSignedDistance(shape, Eigen::Vector3d(p[0], p[1], p[2])) + rho);
    }
    double margin = -worst - need;
    check.margins.push_back({c.id, margin});
    if (margin < check.min_margin_mm) check.min_margin_mm = margin, check.worst_component = c.id;
  }
  check.is_ok = check.min_margin_mm >= 0;
  return check;
}

ContainmentOverMotion::ContainmentOverMotion(const MechanismTemplate& t, const TargetShape& shape,
                                             const Design& design, std::vector<int> parts)
    : t_(t), shape_(shape), need_(t.fabrication.shell_thickness + t.fabrication.min_gap) {
  std::sort(parts.begin(), parts.end());  // the template's order, as CheckContainment reports
  for (int i : parts)
    if (t.components[i].is_inside)
      for (const auto& sc : InsideSamples(t.components[i], design.parts[i]))
        tracked_.push_back({i, sc, Eigen::Vector3d::Zero(), std::numeric_limits<double>::infinity()});
}

bool ContainmentOverMotion::Check(const Design& posed) {
  bool worse = false;
  for (Tracked& k : tracked_) {
    const ComponentState& st = posed.parts[k.part];
    double p[3], rho;
    SampleWorld(t_.components[k.part].kind, k.coefficients, st.x, st.d, st.s, p, &rho);
    const Eigen::Vector3d point(p[0], p[1], p[2]);
    if (std::isfinite(k.last_distance) && k.last_distance + (point - k.last_point).norm() + rho <= worst_) continue;
    k.last_point = point;
    k.last_distance = ExactSignedDistance(shape_, point);
    ++exact_queries_;
    if (k.last_distance + rho > worst_) worst_ = k.last_distance + rho, worst_component_ = t_.components[k.part].id, worse = true;
  }
  return worse;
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
    for (const auto& sc : OutsideSamples(c.kind, 2 * h, r, 3, FreeFace(t, d, static_cast<int>(i)))) {
      double p[3], rho;
      SampleWorld(c.kind, sc, d.parts[i].x, d.parts[i].d, d.parts[i].s, p, &rho);
      least = std::min(least, ExactSignedDistance(shape, Eigen::Vector3d(p[0], p[1], p[2])) - rho);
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
