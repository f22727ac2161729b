#include "session/placement.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

namespace cogform {

bool IsScaledScalar(const char* name) {
  for (const char* n : {"radius", "length", "thickness", "width", "pitch_radius", "semi_major", "crank_radius", "teeth"})
    if (std::strcmp(name, n) == 0) return true;
  return false;
}

namespace {

Box3 DesignBox(const MechanismTemplate& t, const Design& d, bool inside_only) {
  Box3 box;
  for (size_t i = 0; i < t.components.size(); ++i) {
    const auto& c = t.components[i];
    if (c.kind == ComponentKind::kGroundPlane || (inside_only && !c.is_inside)) continue;
    double r, h;
    ProxyDimensions(c.kind, d.parts[i].s, &r, &h);
    double reach = std::sqrt(r * r + h * h);
    box.Extend(d.position(i) + Eigen::Vector3d::Constant(reach));
    box.Extend(d.position(i) - Eigen::Vector3d::Constant(reach));
  }
  return box;
}

// The parts that TOUCH the ground plane (wheels): a lift grows them to keep touching it.
std::vector<int> RestingOnGround(const MechanismTemplate& t) {
  std::vector<int> out;
  int ground = t.ground();
  if (ground < 0) return out;
  for (const auto& c : t.connections)
    if (c.type == ConnectionType::kTouch && (c.a == ground || c.b == ground)) out.push_back(c.a == ground ? c.b : c.a);
  return out;
}

}  // namespace

std::string Placement::Describe() const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "yaw %.0f, scale %.2f, %sshift (%+.0f, %+.0f, %+.0f) mm", yaw_deg, scale,
                lift_mm > 0 ? ("lift " + std::to_string(static_cast<int>(std::lround(lift_mm))) + " mm, ").c_str() : "",
                shift.x(), shift.y(), shift.z());
  return buf;
}

Eigen::Vector3d PlacementPivot(const MechanismTemplate& t, const Design& d) {
  Box3 box = DesignBox(t, d, false);
  Eigen::Vector3d pivot = box.empty() ? Eigen::Vector3d::Zero() : box.center();
  int ground = t.ground();
  if (ground >= 0) pivot.z() = d.parts[ground].x[2];
  return pivot;
}

Design PlaceDesign(const MechanismTemplate& t, const Design& d, const Eigen::Vector3d& pivot, const Placement& p) {
  Design out = d;
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(p.yaw_deg * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (size_t i = 0; i < t.components.size(); ++i) {
    const auto& c = t.components[i];
    if (c.kind == ComponentKind::kGroundPlane) continue;
    out.SetPosition(static_cast<int>(i), pivot + p.shift + p.scale * (turn * (d.position(static_cast<int>(i)) - pivot)));
    Eigen::Vector3d axis = turn * d.axis(static_cast<int>(i));
    for (int k = 0; k < 3; ++k) out.parts[i].d[k] = axis[k];
    const auto& info = KindInfo(c.kind);
    // A gear whose module is free keeps its teeth (and so every ratio) and scales its module.
    const bool module_scales = IsGear(c.kind) && !c.bounds[slot::kModule].is_fixed();
    for (size_t s = 0; s < info.scalars.size(); ++s) {
      double& v = out.parts[i].s[s];
      const int k = static_cast<int>(s);
      bool scaled = IsScaledScalar(info.scalars[s]);
      if (module_scales) scaled = k == slot::kModule || (scaled && k != slot::kTeeth);
      if (scaled) v *= p.scale;
      v = std::clamp(v, c.bounds[s].lo, c.bounds[s].hi);
    }
    if (module_scales) {  // a module clamped at its bound: the teeth that keep the pitch radius
      double* s = out.parts[i].s;
      s[slot::kTeeth] = std::clamp(2 * s[slot::kRadius] / s[slot::kModule], c.bounds[slot::kTeeth].lo, c.bounds[slot::kTeeth].hi);
    }
  }
  if (p.lift_mm != 0) {
    int ground = t.ground();
    std::vector<char> resting(t.components.size(), 0);
    for (int i : RestingOnGround(t)) resting[i] = 1;
    for (size_t i = 0; i < t.components.size(); ++i) {
      if (static_cast<int>(i) == ground) continue;
      out.parts[i].x[2] += p.lift_mm;
      if (resting[i])
        out.parts[i].s[slot::kRadius] =
            std::clamp(out.parts[i].s[slot::kRadius] + p.lift_mm, t.components[i].bounds[slot::kRadius].lo,
                       t.components[i].bounds[slot::kRadius].hi);
    }
  }
  // The user's placements move with the mechanism.
  for (auto& u : out.user)
    u.target = pivot + p.shift + p.scale * (turn * (u.target - pivot)) + Eigen::Vector3d(0, 0, p.lift_mm);
  return out;
}

std::pair<double, double> ProportionalScaleRange(const MechanismTemplate& t) {
  double lo = 0, hi = 1e300;
  for (const auto& f : t.functionals) {
    if (f.type != FunctionalType::kProportional) continue;
    for (size_t k = 0; k < f.parts.size(); ++k) {
      const ScalarBound& b = t.components[f.parts[k]].bounds[f.slots[k]];
      const double v = f.values[k];
      double a = b.lo / v, c = b.hi / v;
      if (v < 0) std::swap(a, c);
      lo = std::max(lo, a);
      hi = std::min(hi, c);
    }
  }
  return {lo, hi};
}

std::vector<Placement> CandidatePlacements(const MechanismTemplate& t, const Design& d, const Box3& shape_box) {
  const bool grounded = t.ground() >= 0;
  const Eigen::Vector3d pivot = PlacementPivot(t, d);
  const Eigen::Vector3d have = shape_box.size();
  std::vector<double> yaws = {0, 180};
  double aspect = std::max(have.x(), have.y()) / std::max(1e-9, std::min(have.x(), have.y()));
  if (aspect < 1.3) yaws = {0, 90, 180, 270};
  // A grounded mechanism stays on the ground; another one starts with its box's centre at the
  // shape's.
  Eigen::Vector3d centre_shift = Eigen::Vector3d::Zero();
  if (!grounded) centre_shift = shape_box.center() - pivot;
  if (grounded) centre_shift.head<2>() = shape_box.center().head<2>() - pivot.head<2>();
  std::vector<Eigen::Vector3d> shifts;
  const std::vector<double> along = {0, -0.125, 0.125, -0.25, 0.25}, across = {0, -0.15, 0.15};
  const std::vector<double> up = grounded ? std::vector<double>{0} : std::vector<double>{0, -0.125, 0.125, -0.25, 0.25};
  for (double fz : up)
    for (double fy : across)
      for (double fx : along) shifts.push_back(centre_shift + Eigen::Vector3d(fx * have.x(), fy * have.y(), fz * have.z()));
  // What rests on the ground grows by the lift: no lift past the least room any of them has
  // below its upper bound (a wheel clamped at its bound would no longer touch the ground).
  const std::vector<int> resting = RestingOnGround(t);
  const auto [scale_lo, scale_hi] = ProportionalScaleRange(t);
  std::vector<Placement> out;
  for (double scale : {1.0, 0.9, 1.15, 0.75, 1.35, 0.6, 1.6, 1.9, 2.25, 2.7, 3.2}) {
    if (scale != 1 && (scale < scale_lo * (1 - 1e-9) || scale > scale_hi * (1 + 1e-9))) continue;
    for (double yaw : yaws) {
      Placement p;
      p.yaw_deg = yaw;
      p.scale = scale;
      // Inside parts larger than the shape cannot fit whatever the shift (scale 1 is always kept).
      Box3 need = DesignBox(t, PlaceDesign(t, d, pivot, p), true);
      if (scale != 1 && !need.empty() && (need.size().array() > have.array() * 1.02).any()) continue;
      std::vector<double> lifts = {0};
      if (grounded) {
        double room = 1e300;
        Design scaled = PlaceDesign(t, d, pivot, p);
        for (int i : resting) room = std::min(room, t.components[i].bounds[slot::kRadius].hi - scaled.parts[i].s[slot::kRadius]);
        for (double f : {0.1, 0.2, 0.3, 0.4})
          if (std::round(f * have.z()) <= room) lifts.push_back(std::round(f * have.z()));
        if (room < 1e299 && room >= 1 && std::round(room) < 0.4 * have.z() && std::round(room) > lifts.back())
          lifts.push_back(std::floor(room));
      }
      for (double lift : lifts) {
        p.lift_mm = lift;
        for (const auto& s : shifts) {
          p.shift = s;
          out.push_back(p);
        }
      }
    }
  }
  return out;
}

}  // namespace cogform
