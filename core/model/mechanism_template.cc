#include "model/mechanism_template.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cogform {

std::optional<FabricationProblem> CheckFabrication(const FabricationParameters& f) {
  struct Range {
    const char* key;
    const char* name;
    double value, lo, hi;
    bool lo_open;  // the lower end itself is refused (a module of 0)
    const char* unit;
  };
  // Past these no printer or toy is served: a 20 mm shell, a 10 mm gap, 200 teeth.
  const Range ranges[] = {{"shell_thickness", "shell thickness d_O", f.shell_thickness, 0, 20, false, " mm"},
                          {"min_gap", "minimal gap d_gap", f.min_gap, 0, 10, false, " mm"},
                          {"min_teeth", "minimum teeth", f.min_teeth, 3, 200, false, ""},
                          {"gear_module", "gear module", f.gear_module, 0, 20, true, " mm"}};
  for (const Range& r : ranges) {
    const bool ok = std::isfinite(r.value) && (r.lo_open ? r.value > r.lo : r.value >= r.lo) && r.value <= r.hi;
    if (ok) continue;
    char why[128];
    std::snprintf(why, sizeof why, r.lo_open ? "must be above %g and at most %g%s, not %g" : "must be between %g and %g%s, not %g",
                  r.lo, r.hi, r.unit, r.value);
    return FabricationProblem{r.key, r.name, why};
  }
  return std::nullopt;
}

const char* ConnectionTypeName(ConnectionType type) {
  switch (type) {
    case ConnectionType::kFix: return "FIX";
    case ConnectionType::kSlide: return "SLIDE";
    case ConnectionType::kTouch: return "TOUCH";
    case ConnectionType::kParallel: return "PARALLEL";
  }
  return "?";
}

const char* FunctionalTypeName(FunctionalType type) {
  switch (type) {
    case FunctionalType::kParallel: return "parallel";
    case FunctionalType::kPerpendicular: return "perpendicular";
    case FunctionalType::kCoaxial: return "coaxial";
    case FunctionalType::kEqualLinearSpeed: return "equal_linear_speed";
    case FunctionalType::kMidplane: return "midplane";
    case FunctionalType::kEqualScalar: return "equal";
    case FunctionalType::kProportional: return "proportional";
  }
  return "?";
}

int MechanismTemplate::IndexOf(const std::string& id) const {
  for (size_t i = 0; i < components.size(); ++i)
    if (components[i].id == id) return static_cast<int>(i);
  return -1;
}

int MechanismTemplate::ground() const {
  for (size_t i = 0; i < components.size(); ++i)
    if (components[i].kind == ComponentKind::kGroundPlane) return static_cast<int>(i);
  return -1;
}

Status ResolveShapeBounds(MechanismTemplate* t, const Eigen::Vector3d& extent) {
  auto resolve = [&](const ShapeShare& share) { return share.fraction * extent[share.extent - 'x']; };
  for (auto& c : t->components) {
    const auto& info = KindInfo(c.kind);
    for (size_t s = 0; s < info.scalars.size(); ++s) {
      ScalarBound& b = c.bounds[s];
      if (!b.is_relative()) continue;
      auto end = [&](const ShapeShare& share, double mm) {
        if (!share.is_set()) return mm;
        double v = resolve(share);
        return share.combine == '>' ? std::max(v, mm) : share.combine == '<' ? std::min(v, mm) : v;
      };
      b.lo = end(b.lo_share, b.lo);
      b.hi = end(b.hi_share, b.hi);
      b.lo_share = b.hi_share = ShapeShare{};
      if (b.lo > b.hi) {
        char buf[320];
        std::snprintf(buf, sizeof buf,
                      "%s: %s.bounds.%s: for this shape (%.1f x %.1f x %.1f mm) the bounds are [%.2f, %.2f] mm, lower above "
                      "upper; the shape is too small or too large for this template at this size (--shape-size)",
                      t->source.c_str(), c.json_path.c_str(), info.scalars[s], extent.x(), extent.y(), extent.z(), b.lo, b.hi);
        return MakeError(buf);
      }
      c.scalars[s] = std::clamp(c.scalars[s], b.lo, b.hi);
    }
  }
  return Ok{};
}

}  // namespace cogform
