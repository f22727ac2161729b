#include "kinematics/forward_simulation.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <queue>

#include "constraints/collision_pair.h"
#include "constraints/expand_template.h"
#include "geometry/containment_check.h"
#include "util/vec3.h"

namespace cogform {
namespace {

constexpr double kDefaultSteerDeg = 25;

// The axle a driver turns: itself when it is an axle, else the axle it is FIXed to (a motor's
// shaft; a wheel's axle when the toy is pushed).
int DrivenAxle(const MechanismTemplate& t, int motor) {
  if (t.components[motor].kind == ComponentKind::kAxle) return motor;
  for (const auto& c : t.connections)
    if (c.type == ConnectionType::kFix && (c.a == motor || c.b == motor)) {
      int other = c.a == motor ? c.b : c.a;
      if (t.components[other].kind == ComponentKind::kAxle) return other;
    }
  return -1;
}

bool IsCoaxialMount(ComponentKind k) {
  return IsGear(k) || k == ComponentKind::kWheel || k == ComponentKind::kPropeller || k == ComponentKind::kAxle;
}

// Spin rates (radians per driver radian, about each component's own axis) from the driven axle:
// parts mounted on an axle turn with it (the sign flips when a part's axis points the other way),
// meshing gears turn the other way in the ratio of their teeth, and wheels on the ground roll at
// the ground speed of the driven ones.
std::vector<double> SpinRates(const MechanismTemplate& t, const Design& d, int axle) {
  int n = static_cast<int>(t.components.size());
  std::vector<double> rate(n, 0);
  std::vector<char> known(n, 0);
  std::queue<int> open;
  auto set = [&](int i, double w) {
    if (known[i]) return;
    known[i] = 1, rate[i] = w, open.push(i);
  };
  set(axle, 1);
  while (!open.empty()) {
    int i = open.front();
    open.pop();
    for (const auto& c : t.connections) {
      if (c.a != i && c.b != i) continue;
      int j = c.a == i ? c.b : c.a;
      ComponentKind ki = t.components[i].kind, kj = t.components[j].kind;
      double same_way = d.axis(i).dot(d.axis(j)) < 0 ? -1 : 1;
      if (c.type == ConnectionType::kFix && IsCoaxialMount(ki) && IsCoaxialMount(kj) &&
          (ki == ComponentKind::kAxle || kj == ComponentKind::kAxle))
        set(j, same_way * rate[i]);
      double ratio = d.parts[i].s[slot::kTeeth] / d.parts[j].s[slot::kTeeth];
      // External spur mesh: the other way about a common axis direction. Bevel pair with both
      // axes towards the apex: the pitch points move together, which gives the same rule.
      if (c.type == ConnectionType::kTouch && ki == ComponentKind::kSpurGear && kj == ki)
        set(j, -same_way * rate[i] * ratio);
      if (c.type == ConnectionType::kTouch && ki == ComponentKind::kBevelGear && kj == ki) set(j, -rate[i] * ratio);
    }
  }
  // Ground speed of the driven wheels (mm per driver radian), then the wheels that roll with it.
  int ground = t.ground();
  double speed = 0;
  for (int i = 0; i < n; ++i)
    if (t.components[i].kind == ComponentKind::kWheel && known[i] && rate[i] != 0)
      speed = std::max(speed, std::abs(rate[i]) * d.parts[i].s[slot::kRadius]);
  double sign = 1;
  for (int i = 0; i < n; ++i)
    if (t.components[i].kind == ComponentKind::kWheel && known[i] && rate[i] != 0) sign = rate[i] > 0 ? 1 : -1;
  if (ground >= 0 && speed > 0)
    for (const auto& c : t.connections) {
      if (c.type != ConnectionType::kTouch || (c.a != ground && c.b != ground)) continue;
      int w = c.a == ground ? c.b : c.a;
      if (t.components[w].kind != ComponentKind::kWheel || known[w]) continue;
      set(w, sign * speed / d.parts[w].s[slot::kRadius]);
    }
  return rate;
}

// The components a steering input carries: everything FIXed, directly or through others, to the
// steered axle, except motors (their housings stay with the body).
std::vector<int> CarriedBy(const MechanismTemplate& t, int axle) {
  std::vector<char> in(t.components.size(), 0);
  std::vector<int> out, stack = {axle};
  in[axle] = 1;
  while (!stack.empty()) {
    int i = stack.back();
    stack.pop_back();
    out.push_back(i);
    for (const auto& c : t.connections) {
      if (c.type != ConnectionType::kFix || (c.a != i && c.b != i)) continue;
      int j = c.a == i ? c.b : c.a;
      if (in[j] || t.components[j].kind == ComponentKind::kMotor) continue;
      in[j] = 1;
      stack.push_back(j);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

Eigen::Vector3d RimPoint(const ComponentState& s, double radius, double angle) {
  double u[3], v[3];
  PerpendicularFrame(s.d, u, v);
  Eigen::Vector3d x(s.x[0], s.x[1], s.x[2]), U(u[0], u[1], u[2]), V(v[0], v[1], v[2]);
  return x + radius * (std::cos(angle) * U + std::sin(angle) * V);
}

// The lowest point of a wheel's rim: where it touches the ground.
Eigen::Vector3d ContactPoint(const ComponentState& s) {
  Eigen::Vector3d x(s.x[0], s.x[1], s.x[2]), d(s.d[0], s.d[1], s.d[2]);
  Eigen::Vector3d down = -Eigen::Vector3d::UnitZ() + d.z() * d;
  if (down.norm() < 1e-12) return x;
  return x + s.s[slot::kRadius] * down.normalized();
}

// Sample-ball clearance of an unconnected pair (mm, the solver's COLLISION measure without d_gap).
struct PairCheck {
  int a, b;
  CollisionPair pair;
};

double Clearance(const PairCheck& p, const Design& d) {
  const ComponentState &A = d.parts[p.a], &B = d.parts[p.b];
  const double* blocks[6] = {A.x, A.d, A.s, B.x, B.d, B.s};
  double worst = 1e300;
  for (int i = 0; i < p.pair.num_residuals(); ++i) worst = std::min(worst, p.pair.Slack(i, blocks));
  return worst;
}

}  // namespace

Design PoseAt(const MechanismTemplate& t, const Design& d, const DriverRun& run, double input) {
  Design posed = d;
  if (run.role != "steer") return posed;
  Eigen::Matrix3d R = Eigen::AngleAxisd(input, run.pivot_axis).toRotationMatrix();
  for (int i : run.moved) {
    Eigen::Vector3d x = R * (d.position(i) - run.pivot) + run.pivot, a = R * d.axis(i);
    for (int k = 0; k < 3; ++k) posed.parts[i].x[k] = x[k], posed.parts[i].d[k] = a[k];
  }
  return posed;
}

Result<SimulationResult> SimulateMechanism(const MechanismTemplate& t, const Design& design, const TargetShape* shape,
                                           const SimulationOptions& options) {
  if (options.samples < 8 || options.samples > 100000) return MakeError("--samples must be between 8 and 100000");
  if (t.drivers.empty()) return MakeError(t.source + ": the template has no drivers to simulate");
  SimulationResult result;
  result.d_gap = t.fabrication.min_gap;
  std::vector<PairCheck> pairs;
  for (auto [a, b] : UnconnectedPairs(t)) {
    double ra, ha, rb, hb;
    ProxyDimensions(t.components[a].kind, design.parts[a].s, &ra, &ha);
    ProxyDimensions(t.components[b].kind, design.parts[b].s, &rb, &hb);
    pairs.push_back({a, b,
                     CollisionPair{t.components[a].kind, t.components[b].kind,
                                   MakeSamples(t.components[a].kind, 2 * ha, ra, 2),
                                   MakeSamples(t.components[b].kind, 2 * hb, rb, 2), 0.0}});
  }

  for (size_t k = 0; k < t.drivers.size(); ++k) {
    const Driver& driver = t.drivers[k];
    DriverRun run;
    run.driver = static_cast<int>(k);
    run.component = t.components[driver.component].id;
    run.role = driver.role;
    int axle = DrivenAxle(t, driver.component);
    if (axle < 0) return MakeError(t.source + ": driver '" + run.component + "' is not FIXed to an axle it could turn");
    int n = options.samples;
    if (driver.role == "steer") {
      double hi = std::isnan(driver.range_hi_deg) ? kDefaultSteerDeg : driver.range_hi_deg;
      double lo = std::isnan(driver.range_lo_deg) ? -kDefaultSteerDeg : driver.range_lo_deg;
      hi *= M_PI / 180, lo *= M_PI / 180;
      run.pivot = design.position(axle);
      run.pivot_axis = design.axis(axle).normalized();
      run.moved = CarriedBy(t, axle);
      run.spin_rates.assign(t.components.size(), 0);
      // 0 -> hi -> lo -> 0: a closed sweep, so every trajectory ends where it starts.
      for (int s = 0; s <= n; ++s) {
        double f = 4.0 * s / n, a;
        if (f <= 1) a = f * hi;
        else if (f <= 3) a = hi + (f - 1) * 0.5 * (lo - hi);
        else a = lo + (f - 3) * (0 - lo);
        run.inputs.push_back(a);
      }
      for (int i : run.moved)
        if (t.components[i].kind == ComponentKind::kWheel) run.trajectories.push_back({t.components[i].id, "contact", {}, false});
    } else {
      run.spin_rates = SpinRates(t, design, axle);
      // One revolution of the slowest turning wheel (or of the driven axle without wheels).
      double slowest = 1;
      for (size_t i = 0; i < t.components.size(); ++i)
        if (t.components[i].kind == ComponentKind::kWheel && run.spin_rates[i] != 0)
          slowest = std::min(slowest, std::abs(run.spin_rates[i]));
      double end = 2 * M_PI / slowest;
      for (int s = 0; s <= n; ++s) run.inputs.push_back(end * s / n);
      for (size_t i = 0; i < t.components.size(); ++i) {
        if (run.spin_rates[i] == 0) continue;
        run.moved.push_back(static_cast<int>(i));
        if (t.components[i].kind == ComponentKind::kWheel || IsGear(t.components[i].kind))
          run.trajectories.push_back({t.components[i].id, "rim", {}, false});
        if (t.components[i].kind == ComponentKind::kPropeller)
          run.trajectories.push_back({t.components[i].id, "tip", {}, false});
      }
    }
    for (int i : run.moved)
      if (t.components[i].kind != ComponentKind::kWheel && !IsGear(t.components[i].kind) &&
          t.components[i].kind != ComponentKind::kPropeller &&
          t.components[i].kind != ComponentKind::kAxle && t.components[i].kind != ComponentKind::kSteering)
        return MakeError(t.source + ": driver '" + run.component + "' moves '" + t.components[i].id +
                         "', a part this build cannot simulate yet");

    std::vector<int> moved_inside;
    for (int i : run.moved)
      if (t.components[i].is_inside) moved_inside.push_back(i);
    bool poses_change = driver.role == "steer";
    for (size_t s = 0; s < run.inputs.size(); ++s) {
      double input = run.inputs[s];
      Design posed = PoseAt(t, design, run, input);
      for (auto& traj : run.trajectories) {
        int i = t.IndexOf(traj.component);
        const ComponentState& st = posed.parts[i];
        traj.points.push_back(traj.point == "contact" ? ContactPoint(st)
                                                      : RimPoint(st, st.s[slot::kRadius], run.spin_rates[i] * input));
      }
      // Spinning parts are round, so their clearances only change when something is carried.
      if (!poses_change && s > 0) continue;
      for (const auto& p : pairs) {
        double c = Clearance(p, posed);
        if (c < run.worst_clearance_mm)
          run.worst_clearance_mm = c, run.worst_sample = static_cast<int>(s), run.worst_a = t.components[p.a].id,
          run.worst_b = t.components[p.b].id;
      }
      if (shape && !moved_inside.empty() && poses_change) {
        ContainmentCheck check = CheckContainment(t, *shape, posed, &moved_inside);
        if (check.min_margin_mm < run.worst_containment_margin_mm)
          run.worst_containment_margin_mm = check.min_margin_mm, run.worst_containment_sample = static_cast<int>(s),
          run.worst_contained = check.worst_component;
      }
    }
    for (auto& traj : run.trajectories)
      traj.is_closed = traj.points.size() > 2 && (traj.points.back() - traj.points.front()).norm() < 1e-6;
    if (run.worst_clearance_mm < result.worst_clearance_mm)
      result.worst_clearance_mm = run.worst_clearance_mm, result.worst_run = static_cast<int>(k);
    result.runs.push_back(std::move(run));
  }
  return result;
}

}  // namespace cogform
