#include "fabrication/component_solid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <queue>
#include <tuple>

#include "fabrication/gear_profile.h"
#include "fabrication/polygon2d.h"
#include "model/connection_catalogue.h"
#include "util/vec3.h"

namespace cogform {
namespace {

using K = ComponentKind;

// Chord error of round outlines (mm): well below any voxel the parts are made at.
constexpr double kRoundTolerance = 0.01;
// The least material around a pin's bore in a link's eye (mm).
constexpr double kEyeWall = 0.8;

std::string Fixed(double v, int digits = 3) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

Eigen::Isometry3d ComponentFrame(const Design& d, int i) { return FrameAlong(d.position(i), d.axis(i)); }

double AngleInFrame(const Eigen::Isometry3d& frame, const Eigen::Vector3d& world_point) {
  Eigen::Vector3d q = frame.inverse() * world_point;
  return std::atan2(q.y(), q.x());
}

Polygon2 Rotated(const Polygon2& p, double angle) {
  double c = std::cos(angle), s = std::sin(angle);
  Polygon2 out;
  out.reserve(p.size());
  for (const auto& q : p) out.emplace_back(c * q.x() - s * q.y(), s * q.x() + c * q.y());
  return out;
}

Mesh BoxMesh(const Eigen::Isometry3d& frame, const Eigen::Vector3d& half) {
  Mesh m;
  for (int k = 0; k < 8; ++k)
    m.vertices.push_back(frame * Eigen::Vector3d((k & 1 ? 1 : -1) * half.x(), (k & 2 ? 1 : -1) * half.y(),
                                                 (k & 4 ? 1 : -1) * half.z()));
  const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& t : f) m.triangles.push_back({t[0], t[1], t[2]});
  return m;
}

int Other(const Connection& c, int i) { return c.a == i ? c.b : c.a; }

// Identical elliptic outlines are generated once (TAPPING has five of them).
struct OutlineCache {
  std::mutex mutex;
  std::map<std::tuple<double, double, int, double, double>, Polygon2> outlines;
};
OutlineCache& EllipticCache() {
  static OutlineCache cache;
  return cache;
}

// The elliptic gear's odd tooth count nearest to its perimeter / (pi m0).
int EllipticTeeth(double perimeter, double module) {
  int n = std::max(5, static_cast<int>(std::lround(perimeter / (M_PI * module))));
  if (n % 2 == 0) n += (perimeter / (M_PI * module) > n) ? 1 : -1;
  return std::max(5, n);
}

// A spur outline with its tips trimmed where profile shift would make them pointed (a land of a
// quarter module at least, as is usual for shifted pinions).
Result<Polygon2> SpurOutline(double radius, int teeth, RackCutter cutter) {
  for (int attempt = 0;; ++attempt) {
    auto outline = GenerateSpurOutline(radius, teeth, cutter);
    if (!outline) return outline;
    double tip = radius + (cutter.addendum + cutter.profile_shift) * cutter.module;
    double land = ToothThicknessAt(*outline, tip - 0.02 * cutter.module, 0);
    if (land >= 0.25 * cutter.module || attempt >= 8 || cutter.addendum <= 0.6) return outline;
    cutter.addendum -= 0.05;
  }
}

}  // namespace

Result<std::vector<SolidPlan>> PlanSolids(const MechanismTemplate& t, const Design& d, const FabOptions& options,
                                          double d_gap) {
  int n = static_cast<int>(t.components.size());
  std::vector<SolidPlan> plans(n);
  for (int i = 0; i < n; ++i) {
    const ComponentSpec& c = t.components[i];
    SolidPlan& p = plans[i];
    const double* s = d.parts[i].s;
    switch (c.kind) {
      case K::kGroundPlane:
        p.is_printed = false, p.not_printed = "the ground";
        break;
      case K::kMotor:
        p.is_printed = false, p.not_printed = "bought: a motor (its holder is printed with the body)";
        break;
      case K::kAxle:
        for (const auto& cn : t.connections)
          if (cn.b == i && IsJoint(t, cn, Joint::kMotorOnShaft))
            p.is_printed = false, p.not_printed = "bought: the shaft of motor '" + t.components[cn.a].id + "'";
        break;
      case K::kSpurGear:
      case K::kBevelGear: {
        double z = s[slot::kTeeth];
        if (!IsWholeTeeth(z))
          return MakeError("gear '" + c.id + "' has " + Fixed(z) +
                           " teeth: a printed gear needs whole teeth (cogform retarget rounds them unless told "
                           "--fractional-teeth, or add {\"round_teeth\": true} to the edit script)");
        p.teeth = static_cast<int>(std::lround(z));
        p.module = s[slot::kModule];
        if (p.teeth < 5) return MakeError("gear '" + c.id + "' has " + std::to_string(p.teeth) + " teeth: at least 5 are needed to print it");
        if (std::abs(s[slot::kRadius] - 0.5 * p.module * p.teeth) > 1e-3)
          return MakeError("gear '" + c.id + "': its pitch radius " + Fixed(s[slot::kRadius]) + " mm is not module x teeth / 2 = " +
                           Fixed(0.5 * p.module * p.teeth) + " mm");
        break;
      }
      case K::kEllipticGear: {
        PitchCurve curve = PitchCurve::EllipseAboutFocus(s[slot::kSemiMajor], s[slot::kEccentricity]);
        p.teeth = EllipticTeeth(curve.length(), t.fabrication.gear_module);
        p.module = curve.length() / (M_PI * p.teeth);
        p.phase = s[slot::kPhase] + PhaseOffset(d.parts[i].d);  // in FrameAlong's frame
        break;
      }
      case K::kBar:
      case K::kRod: {
        double w = s[slot::kBarWidth];
        p.eye_radius = {0, 0};
        bool has_normal = false;
        for (const auto& cn : t.connections) {
          if (cn.a != i || !IsJoint(t, cn, Joint::kLinkOnPin)) continue;
          int end = cn.at == "end+" ? 1 : 0;
          p.eye_radius[end] = std::max(0.5 * w, d.parts[cn.b].s[slot::kRadius] + d_gap + kEyeWall);
          if (!has_normal) p.plate_normal = d.axis(cn.b).normalized(), has_normal = true;
        }
        if (!has_normal) {
          double dd[3] = {d.parts[i].d[0], d.parts[i].d[1], d.parts[i].d[2]}, u[3], v[3];
          PerpendicularFrame(dd, u, v);
          p.plate_normal = Eigen::Vector3d(u[0], u[1], u[2]);
        }
        break;
      }
      case K::kSteering:
        p.shaft_axis = Eigen::Vector3d::UnitZ();
        for (const auto& cn : t.connections)
          if (cn.a == i && cn.at == "center" && IsJoint(t, cn, Joint::kSteeringOnShaft)) p.shaft_axis = d.axis(cn.b).normalized();
        break;
      default:
        break;
    }
  }

  // Profile shift: each set of meshing spur gears alternates +x, -x so every centre distance stays
  // m (z1 + z2) / 2; x removes the undercut of the smallest gear as far as the others allow.
  std::vector<int> colour(n, -1);
  for (int root = 0; root < n; ++root) {
    if (t.components[root].kind != K::kSpurGear || colour[root] >= 0) continue;
    std::vector<int> members;
    bool bipartite = true;
    std::queue<int> open;
    colour[root] = 0, open.push(root);
    while (!open.empty()) {
      int g = open.front();
      open.pop();
      members.push_back(g);
      for (const auto& cn : t.connections) {
        if ((cn.a != g && cn.b != g) || !IsJoint(t, cn, Joint::kSpurMesh)) continue;
        int o = Other(cn, g);
        if (colour[o] < 0) colour[o] = 1 - colour[g], open.push(o);
        else if (colour[o] == colour[g]) bipartite = false;
      }
    }
    if (!bipartite || members.size() < 2) continue;
    double best_x = 0;
    int best_side = 0;
    for (int side = 0; side < 2; ++side) {
      double need = 0, allow = 0.6;
      for (int g : members) {
        double z = plans[g].teeth;
        if (colour[g] == side) need = std::max(need, 1 - z / 17.0);
        else allow = std::min(allow, z / 17.0 - 1);
      }
      double x = std::clamp(std::min(need, allow), 0.0, 0.6);
      if (x > best_x) best_x = x, best_side = side;
    }
    for (int g : members) plans[g].shift = colour[g] == best_side ? best_x : -best_x;
  }

  // Bevel gears: the pitch cone of each pair (axes at right angles, each pointing at the apex).
  for (const auto& cn : t.connections) {
    if (!IsJoint(t, cn, Joint::kBevelMesh)) continue;
    for (int side = 0; side < 2; ++side) {
      int g = side ? cn.b : cn.a, o = side ? cn.a : cn.b;
      double r = d.parts[g].s[slot::kRadius], ro = d.parts[o].s[slot::kRadius];
      SolidPlan& p = plans[g];
      p.pitch_angle = std::atan2(r, ro);
      double cone = std::hypot(r, ro);
      p.apex = d.position(g) + cone * std::cos(p.pitch_angle) * d.axis(g).normalized();
      // Along the cone from the pitch circle towards the apex: a third of the cone at most, and no
      // more of the axis than half the gear's thickness.
      p.face_width = std::min(0.5 * d.parts[g].s[slot::kLength] / std::cos(p.pitch_angle), cone / 3);
    }
  }

  // Tooth phases: along every meshing pair (spur or bevel), the driven gear has a space where the
  // driving gear has a tooth at their pitch point.
  std::vector<char> phased(n, 0);
  for (int root = 0; root < n; ++root) {
    if (!IsGear(t.components[root].kind) || phased[root]) continue;
    phased[root] = 1;
    std::queue<int> open;
    open.push(root);
    while (!open.empty()) {
      int a = open.front();
      open.pop();
      for (const auto& cn : t.connections) {
        if ((cn.a != a && cn.b != a) || !(IsJoint(t, cn, Joint::kSpurMesh) || IsJoint(t, cn, Joint::kBevelMesh))) continue;
        int b = Other(cn, a);
        if (phased[b]) continue;
        Eigen::Vector3d ca = d.position(a), cb = d.position(b), da = d.axis(a).normalized(), db = d.axis(b).normalized();
        Eigen::Vector3d toward = (cb - ca) - (cb - ca).dot(da) * da;
        if (toward.norm() < 1e-9) continue;
        double ra = d.parts[a].s[slot::kRadius], rb = d.parts[b].s[slot::kRadius];
        Eigen::Vector3d pitch_point = ca + ra * toward.normalized();
        Eigen::Isometry3d fa = ComponentFrame(d, a), fb = ComponentFrame(d, b);
        double pitch_a = 2 * M_PI / plans[a].teeth;
        double delta = std::remainder(AngleInFrame(fa, pitch_point) - plans[a].phase, pitch_a);
        double arc = -delta * ra;  // from the pitch point to a's tooth, along a's turning direction
        Eigen::Vector3d ta = da.cross(toward.normalized());
        Eigen::Vector3d nb = (pitch_point - cb) - (pitch_point - cb).dot(db) * db;
        Eigen::Vector3d tb = db.cross(nb.normalized());
        double sign = ta.dot(tb) > 0 ? 1 : -1;
        double space = AngleInFrame(fb, pitch_point) + sign * arc / rb;
        plans[b].phase = std::remainder(space - M_PI / plans[b].teeth, 2 * M_PI);
        phased[b] = 1;
        open.push(b);
      }
    }
  }
  (void)options;
  return plans;
}

double RevolvedShell::Distance(const Eigen::Vector3d& world) const {
  Eigen::Vector3d q = frame.inverse() * world;
  return RevolvedDistance(profile, std::hypot(q.x(), q.y()), q.z());
}

Box3 RevolvedShell::Bounds() const {
  Box3 local;
  for (const auto& p : profile) {
    local.Extend(Eigen::Vector3d(-p.x(), -p.x(), p.y()));
    local.Extend(Eigen::Vector3d(p.x(), p.x(), p.y()));
  }
  return TransformedBox(local, frame, 0);
}

Status ComponentSolid::AddRevolved(const Polygon2& profile, const Eigen::Isometry3d& frame) {
  double reach = 0;
  for (const auto& p : profile) reach = std::max(reach, p.x());
  auto m = RevolveProfile(profile, frame, SidesFor(reach, kRoundTolerance));
  if (!m) return m.error();
  revolved.push_back({shells.size(), profile, frame});
  shells.push_back(std::move(*m));
  return Ok{};
}

Status ComponentSolid::AddExtruded(const Polygon2& outline, const Eigen::Isometry3d& frame, double z0, double z1) {
  auto m = ExtrudeOutline(outline, frame, z0, z1);
  if (!m) return m.error();
  extruded.push_back({shells.size(), outline, frame, z0, z1});
  shells.push_back(std::move(*m));
  return Ok{};
}

Status ComponentSolid::AddCylinder(const Eigen::Isometry3d& frame, double r, double z0, double z1) {
  return AddRevolved({{0, z0}, {r, z0}, {r, z1}, {0, z1}}, frame);
}

Result<ComponentSolid> BuildSolid(const MechanismTemplate& t, const Design& d, int i, const SolidPlan& plan,
                                  const FabOptions& options) {
  ComponentSolid solid;
  std::vector<Mesh>& shells = solid.shells;
  if (!plan.is_printed) return solid;
  const ComponentSpec& c = t.components[i];
  const double* s = d.parts[i].s;
  Eigen::Isometry3d frame = ComponentFrame(d, i);
  auto add = [&](Result<Mesh> m) -> Status {
    if (!m) return MakeError("component '" + c.id + "': " + m.error().message);
    shells.push_back(std::move(*m));
    return Ok{};
  };
  auto named = [&](Status st) -> Status {
    if (!st) return MakeError("component '" + c.id + "': " + st.error().message);
    return st;
  };
  Status st = Ok{};
  switch (c.kind) {
    case K::kAxle:
    case K::kPin:
    case K::kHandle:
    case K::kSplitBoard:
    case K::kDrivingDisk:
      st = named(solid.AddCylinder(frame, s[slot::kRadius], -0.5 * s[slot::kLength], 0.5 * s[slot::kLength]));
      break;
    case K::kSpurGear: {
      RackCutter cutter;
      cutter.module = plan.module, cutter.profile_shift = plan.shift, cutter.backlash = options.backlash_mm;
      auto outline = SpurOutline(0.5 * plan.module * plan.teeth, plan.teeth, cutter);
      if (!outline) return MakeError("gear '" + c.id + "': " + outline.error().message);
      st = named(solid.AddExtruded(Rotated(*outline, plan.phase), frame, -0.5 * s[slot::kLength], 0.5 * s[slot::kLength]));
      break;
    }
    case K::kBevelGear: {
      if (plan.pitch_angle <= 0) return MakeError("bevel gear '" + c.id + "' meshes with no other bevel gear");
      double r = s[slot::kRadius], g = plan.pitch_angle, cg = std::cos(g);
      RackCutter cutter;
      cutter.module = plan.module, cutter.backlash = options.backlash_mm;
      // Tredgold: the teeth of the back cone are those of a spur gear of radius r / cos(g).
      double rv = r / cg, zv = plan.teeth / cg;
      auto piece = GenerateToothPiece(rv, zv, cutter);
      if (!piece) return MakeError("bevel gear '" + c.id + "': " + piece.error().message);
      Polygon2 outline;
      for (int k = 0; k < plan.teeth; ++k)
        for (size_t j = 0; j + 1 < piece->size(); ++j) {
          const Eigen::Vector2d& q = (*piece)[j];
          double rho = q.norm(), a = std::atan2(q.y(), q.x()) / cg + plan.phase + 2 * M_PI * k / plan.teeth;
          outline.emplace_back(rho * std::cos(a), rho * std::sin(a));
        }
      Eigen::Vector3d axis = d.axis(i).normalized(), centre = d.position(i);
      double cone = r / std::sin(g), kb = r * std::tan(g);
      Eigen::Vector3d back_apex = centre - kb * axis;
      Eigen::Vector3d apex = plan.apex;
      // The teeth run from the design's pitch circle towards the apex, between two planes at right
      // angles to the axis: so the gear stays within the cylinder the solver keeps clear (pitch
      // radius plus module, half its thickness each way), where teeth centred on that circle
      // would reach a module past it at their outer end.
      double inner = (cone - plan.face_width) / cone;
      st = add(LoftOutline(outline, [&](const Eigen::Vector2d& q, int face) {
        double rho = q.norm(), a = std::atan2(q.y(), q.x());
        Eigen::Vector3d e = frame.linear() * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
        Eigen::Vector3d on_back_cone = back_apex + rho * (r * e + kb * axis) / rv;
        // Along the ray from the apex to the plane of the pitch circle.
        double lambda = (centre - apex).dot(axis) / (on_back_cone - apex).dot(axis);
        Eigen::Vector3d on_plane = apex + lambda * (on_back_cone - apex);
        return Eigen::Vector3d(face ? apex + inner * (on_plane - apex) : on_plane);
      }));
      break;
    }
    case K::kEllipticGear: {
      double a = s[slot::kSemiMajor], e = s[slot::kEccentricity];
      auto key = std::make_tuple(a, e, plan.teeth, plan.module, options.backlash_mm);
      Polygon2 outline;
      {
        OutlineCache& cache = EllipticCache();
        std::unique_lock<std::mutex> lock(cache.mutex);
        auto it = cache.outlines.find(key);
        if (it != cache.outlines.end()) outline = it->second;
      }
      if (outline.empty()) {
        RackCutter cutter;
        cutter.module = plan.module, cutter.backlash = options.backlash_mm;
        auto generated = GenerateGearOutline(PitchCurve::EllipseAboutFocus(a, e), plan.teeth, cutter);
        if (!generated) return MakeError("elliptic gear '" + c.id + "': " + generated.error().message);
        outline = *generated;
        std::unique_lock<std::mutex> lock(EllipticCache().mutex);
        EllipticCache().outlines[key] = outline;
      }
      st = named(solid.AddExtruded(Rotated(outline, plan.phase), frame, -0.5 * s[slot::kLength], 0.5 * s[slot::kLength]));
      break;
    }
    case K::kWheel: {
      double R = s[slot::kRadius], w = s[slot::kLength];
      int axle = AxleOf(t, i);
      double bore = axle >= 0 ? d.parts[axle].s[slot::kRadius] : 1.5;
      double rim = std::clamp(0.15 * R, 1.5, 4.0), web = std::max(1.5, 0.3 * w);
      double hub = std::min(std::max(bore + options.wall_mm + 1.5, 0.3 * R), R - rim - 1.0);
      Polygon2 profile;
      if (hub <= bore + 0.5 || R - rim <= hub + 0.5) {
        profile = {{0, -0.5 * w}, {R, -0.5 * w}, {R, 0.5 * w}, {0, 0.5 * w}};
      } else {
        profile = {{0, -0.5 * w},        {hub, -0.5 * w},     {hub, -0.5 * web},    {R - rim, -0.5 * web},
                   {R - rim, -0.5 * w},  {R, -0.5 * w},       {R, 0.5 * w},         {R - rim, 0.5 * w},
                   {R - rim, 0.5 * web}, {hub, 0.5 * web},    {hub, 0.5 * w},       {0, 0.5 * w}};
      }
      st = named(solid.AddRevolved(profile, frame));
      break;
    }
    case K::kPropeller: {
      double R = s[slot::kRadius], h = s[slot::kLength];
      int axle = AxleOf(t, i);
      double bore = axle >= 0 ? d.parts[axle].s[slot::kRadius] : 1.5;
      double hub = std::min(std::max(bore + options.wall_mm + 0.8, 0.15 * R), 0.5 * R);
      st = named(solid.AddCylinder(frame, hub, -0.5 * h, 0.5 * h));
      if (!st) return st.error();
      double chord = std::clamp(0.3 * R, 2.0, 12.0), thick = std::clamp(0.3 * h, 0.8, 2.0);
      // The pitch that keeps the blade within the hub's height: chord sin b + thick cos b <= 0.95 h.
      double pitch = 0;
      for (double b = 0; b <= 35 * M_PI / 180; b += M_PI / 360)
        if (chord * std::sin(b) + thick * std::cos(b) <= 0.95 * h) pitch = b;
      for (int side = 0; side < 2; ++side) {
        double dir = side ? -1 : 1;
        Eigen::Isometry3d blade = frame;
        Eigen::Vector3d radial = frame.linear().col(0) * dir, tangent = frame.linear().col(1) * dir, up = frame.linear().col(2);
        blade.linear().col(0) = radial;
        blade.linear().col(1) = std::cos(pitch) * tangent + std::sin(pitch) * up;
        blade.linear().col(2) = radial.cross(blade.linear().col(1));
        double r0 = 0.7 * hub, r1 = R - 0.05;
        blade.translation() = frame.translation() + 0.5 * (r0 + r1) * radial;
        shells.push_back(BoxMesh(blade, Eigen::Vector3d(0.5 * (r1 - r0), 0.5 * chord, 0.5 * thick)));
      }
      break;
    }
    case K::kBar:
    case K::kRod: {
      double L = s[slot::kBarLength], w = s[slot::kBarWidth];
      Eigen::Vector3d n_ = plan.plate_normal.normalized(), along = d.axis(i).normalized();
      along = (along - along.dot(n_) * n_).normalized();
      Eigen::Isometry3d plate = Eigen::Isometry3d::Identity();
      plate.linear().col(0) = along, plate.linear().col(1) = n_.cross(along), plate.linear().col(2) = n_;
      plate.translation() = d.position(i);
      if (c.kind == K::kBar) {
        double Re = std::max({plan.eye_radius[0], plan.eye_radius[1], 0.5 * w});
        double web = 0.5 * w, half = 0.5 * L;
        Polygon2 outline;
        int sides = SidesFor(Re, kRoundTolerance, 24);
        if (Re <= web + 1e-9 || half < Re) {
          // A stadium: the eyes' hull.
          for (int k = 0; k <= sides / 2; ++k) {
            double a = -M_PI / 2 + M_PI * k / (sides / 2);
            outline.emplace_back(half + Re * std::cos(a), Re * std::sin(a));
          }
          for (int k = 0; k <= sides / 2; ++k) {
            double a = M_PI / 2 + M_PI * k / (sides / 2);
            outline.emplace_back(-half + Re * std::cos(a), Re * std::sin(a));
          }
        } else {
          // Two eyes joined by a narrower web.
          double b = std::asin(web / Re);
          int arc = std::max(8, static_cast<int>(sides * (2 * M_PI - 2 * b) / (2 * M_PI)));
          for (int k = 0; k <= arc; ++k) {
            double a = -M_PI + b + (2 * M_PI - 2 * b) * k / arc;
            outline.emplace_back(half + Re * std::cos(a), Re * std::sin(a));
          }
          for (int k = 0; k <= arc; ++k) {
            double a = b + (2 * M_PI - 2 * b) * k / arc;
            outline.emplace_back(-half + Re * std::cos(a), Re * std::sin(a));
          }
        }
        st = named(solid.AddExtruded(outline, plate, -0.5 * w, 0.5 * w));
      } else {
        st = named(solid.AddCylinder(ComponentFrame(d, i), 0.5 * w, -0.5 * L, 0.5 * L));
        for (int end = 0; end < 2 && st; ++end) {
          if (plan.eye_radius[end] <= 0) continue;
          Eigen::Isometry3d eye = plate;
          eye.translation() = d.position(i) + (end ? 0.5 : -0.5) * L * d.axis(i).normalized();
          st = named(solid.AddCylinder(eye, plan.eye_radius[end], -0.5 * w, 0.5 * w));
        }
      }
      break;
    }
    case K::kSteering: {
      Eigen::Vector3d x = d.axis(i).normalized(), z = plan.shaft_axis - plan.shaft_axis.dot(x) * x;
      if (z.norm() < 1e-9) z = Eigen::Vector3d::UnitZ();
      z.normalize();
      Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
      f.linear().col(0) = x, f.linear().col(1) = z.cross(x), f.linear().col(2) = z;
      f.translation() = d.position(i);
      double half_t = 0.5 * s[slot::kBeamWidth] / std::sqrt(2.0);  // the box inside the capsule's radius
      shells.push_back(BoxMesh(f, Eigen::Vector3d(0.5 * s[slot::kBeamLength], half_t, half_t)));
      break;
    }
    default:
      return MakeError("component '" + c.id + "' of type '" + KindInfo(c.kind).name + "' has no printable solid yet");
  }
  if (!st) return st.error();
  return solid;
}

std::vector<Primitive> SolidEnvelope(const MechanismTemplate& t, const Design& d, int i, const SolidPlan& plan,
                                     const std::vector<Mesh>& solid) {
  std::vector<Primitive> out;
  const ComponentSpec& c = t.components[i];
  const double* s = d.parts[i].s;
  Eigen::Vector3d x = d.position(i), axis = d.axis(i).normalized();
  switch (c.kind) {
    case K::kBar: {
      Eigen::Vector3d n_ = plan.plate_normal.normalized();
      double Re = std::max({plan.eye_radius[0], plan.eye_radius[1], 0.5 * s[slot::kBarWidth]});
      out.push_back(Primitive::Slab(x, axis, n_, Re, 0.5 * s[slot::kBarLength], 0.5 * s[slot::kBarWidth],
                                    0.5 * s[slot::kBarWidth]));
      return out;
    }
    case K::kRod: {
      out.push_back(Primitive::Cylinder(x, axis, 0.5 * s[slot::kBarWidth], 0.5 * s[slot::kBarLength]));
      for (int end = 0; end < 2; ++end)
        if (plan.eye_radius[end] > 0)
          out.push_back(Primitive::Cylinder(x + (end ? 0.5 : -0.5) * s[slot::kBarLength] * axis, plan.plate_normal,
                                            plan.eye_radius[end], 0.5 * s[slot::kBarWidth]));
      return out;
    }
    case K::kSteering: {
      Eigen::Vector3d z = plan.shaft_axis - plan.shaft_axis.dot(axis) * axis;
      if (z.norm() < 1e-9) z = Eigen::Vector3d::UnitZ();
      z.normalize();
      Eigen::Matrix3d axes;
      axes.col(0) = axis, axes.col(1) = z.cross(axis), axes.col(2) = z;
      double half_t = 0.5 * s[slot::kBeamWidth] / std::sqrt(2.0);
      out.push_back(Primitive::Box(x, axes, Eigen::Vector3d(0.5 * s[slot::kBeamLength], half_t, half_t)));
      return out;
    }
    case K::kMotor:
      out.push_back(Primitive::Cylinder(x, axis, s[slot::kRadius], 0.5 * s[slot::kLength]));
      return out;
    case K::kGroundPlane:
      return out;
    default:
      break;
  }
  // Round parts: the cylinder about the axis that holds every vertex of the solid (or the
  // proxy when nothing is printed: a bought shaft still takes room).
  double r = 0, lo = 1e300, hi = -1e300;
  for (const auto& m : solid)
    for (const auto& v : m.vertices) {
      Eigen::Vector3d q = v - x;
      double along = q.dot(axis);
      r = std::max(r, (q - along * axis).norm());
      lo = std::min(lo, along), hi = std::max(hi, along);
    }
  if (lo > hi) {
    double pr, ph;
    ProxyDimensions(c.kind, s, &pr, &ph);
    r = pr, lo = -ph, hi = ph;
  }
  out.push_back(Primitive::Cylinder(x + 0.5 * (lo + hi) * axis, axis, r, 0.5 * (hi - lo)));
  return out;
}

}  // namespace cogform
