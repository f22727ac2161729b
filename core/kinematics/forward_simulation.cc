#include "kinematics/forward_simulation.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <queue>
#include <set>

#include <ceres/ceres.h>

#include "constraints/bar_on_pin.h"
#include "constraints/collision_pair.h"
#include "constraints/connected_set.h"
#include "constraints/crank_pin.h"
#include "constraints/elliptic_gear_mesh.h"
#include "constraints/parallel_axes.h"
#include "constraints/point_on_line.h"
#include "constraints/proximal_anchor.h"
#include "constraints/rod_through_board.h"
#include "constraints/expand_template.h"
#include "geometry/containment_check.h"
#include "geometry/sweep_and_prune.h"
#include "model/connection_catalogue.h"
#include "solver/unit_axis_manifold.h"
#include "util/vec3.h"

namespace cogform {
namespace {

constexpr double kDefaultSteerDeg = 25;
// A joint closes within 0.1 micrometre. The design holds its pin axes parallel only to the
// solver's hard tolerance (1e-6), so links doubled in layers 30 mm apart along a pin disagree by
// a few 1e-6 mm; a real lock-up leaves joints open by millimetres.
constexpr double kClosureToleranceMm = 1e-4;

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

// Holds a point's coordinate along a fixed direction at its design value. Links and joint pins
// may slide along the (parallel) pins without any joint noticing; the weak pull towards the last
// pose leaves that slide to wander by micrometres per turn, so periodic motions would not close.
struct AlongAxisAnchor {
  Eigen::Vector3d x0, axis;
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = (x[0] - x0.x()) * axis.x() + (x[1] - x0.y()) * axis.y() + (x[2] - x0.z()) * axis.z();
    return true;
  }
};

// Pins parallel to within this (radians): a design holds them to the solver's 1e-6; 1e-4 over
// a 30 mm link is 3 micrometres, inside what a joint closes to.
constexpr double kPlanarTolerance = 1e-4;

std::string FormatDegrees(double radians) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", radians * 180 / M_PI);
  return text;
}

// Loop closure of the planar linkages a run drives. Crank pins follow their disks' phase; bars
// and the pins that join two bars are unknowns, solved at each sample from the previous pose
// (a weak pull towards it removes the motions the joints do not see, like sliding along a pin).
// A pin whose links all lead to one other place is a pivot fixed in the frame.
class LinkageClosure {
 public:
  LinkageClosure(const MechanismTemplate& t, const Design& d, const std::vector<double>& rates)
      : state_(d), problem_(ProblemOptions()) {
    int n = static_cast<int>(t.components.size());
    // A pin joins the linkage when its links lead to two or more different places (other pins,
    // or a guide a rod slides through); a pin whose links all lead to one place is a pivot fixed
    // in the frame (the plates of a doubled rocker all lead to its other pin).
    std::vector<std::set<int>> leads_to(n);
    for (const auto& c : t.connections) {
      if (!IsJoint(t, c, cogform::Joint::kLinkOnPin)) continue;
      for (const auto& o : t.connections) {
        if (o.a != c.a || &o == &c) continue;
        if (IsJoint(t, o, cogform::Joint::kLinkOnPin) || IsJoint(t, o, cogform::Joint::kRodThroughBoard)) leads_to[c.b].insert(o.b);
      }
    }
    for (const auto& c : t.connections) {
      if (IsJoint(t, c, cogform::Joint::kPinOnCrank) && rates[c.b] != 0)
        cranks_.push_back({c.a, c.b, d.parts[c.b].s[slot::kPhase], (d.position(c.a) - d.position(c.b)).dot(d.axis(c.b))});
    }
    std::vector<char> moving(n, 0);
    for (const auto& k : cranks_) moving[k.pin] = 1;
    // Bars reachable from a crank pin through joints; pins joining two bars move with them.
    for (bool grew = true; grew;) {
      grew = false;
      for (const auto& c : t.connections) {
        if (!IsJoint(t, c, cogform::Joint::kLinkOnPin)) continue;
        bool pin_moves = moving[c.b] || (leads_to[c.b].size() >= 2 && moving[c.a]);
        if (pin_moves && !moving[c.b]) moving[c.b] = 1, grew = true;
        if (moving[c.b] && !moving[c.a]) moving[c.a] = 1, grew = true;
      }
    }
    // Handles ride on the ends of moving links.
    for (const auto& c : t.connections)
      if (IsJoint(t, c, cogform::Joint::kHandleAtEnd) && moving[c.b])
        moving[c.a] = 1, handles_.push_back({c.a, c.b, c.at == "end+" ? 1.0 : -1.0});
    for (int i = 0; i < n; ++i)
      if (moving[i]) parts_.push_back(i);
    for (const auto& c : t.connections) {
      std::string name = t.components[c.a].id + " " + c.at + " on " + t.components[c.b].id;
      if (IsJoint(t, c, cogform::Joint::kLinkOnPin) && moving[c.a])
        joints_.push_back({c.a, c.b, c.at == "end+" ? 1.0 : -1.0, name});
      if (IsJoint(t, c, cogform::Joint::kRodThroughBoard) && moving[c.a])
        sliders_.push_back({c.a, c.b, t.components[c.a].id + " through " + t.components[c.b].id, nullptr});
    }
    anchor_ = state_;
    for (const auto& j : joints_) {
      ComponentState &p = state_.parts[j.pin], &b = state_.parts[j.bar];
      costs_.emplace_back(BarOnPin::Create(j.end, 0));
      problem_.AddResidualBlock(costs_.back().get(), nullptr, {p.x, p.d, p.s, b.x, b.d, b.s});
    }
    // A slider's hole is where the rod crosses the board in the design: while moving, the rod
    // keeps passing through that point along the board's normal (the design's hinge lets it sit
    // anywhere inside the rim; the cut hole does not).
    for (auto& sl : sliders_) {
      ComponentState &board = state_.parts[sl.board], &rod = state_.parts[sl.rod];
      Eigen::Vector3d xr(rod.x[0], rod.x[1], rod.x[2]), dr(rod.d[0], rod.d[1], rod.d[2]);
      Eigen::Vector3d xb(board.x[0], board.x[1], board.x[2]), db(board.d[0], board.d[1], board.d[2]);
      Eigen::Vector3d hole = xr + ((xb - xr).dot(db) / dr.dot(db)) * dr;
      sl.hole = std::make_unique<ComponentState>(board);
      for (int k = 0; k < 3; ++k) sl.hole->x[k] = hole[k];
      costs_.emplace_back(PointOnLine::Create(0, slot::kLength));
      problem_.AddResidualBlock(costs_.back().get(), nullptr, {rod.x, rod.d, sl.hole->x, sl.hole->d, sl.hole->s});
      costs_.emplace_back(ParallelAxes::Create());
      problem_.AddResidualBlock(costs_.back().get(), nullptr, {rod.d, board.d});
      for (double* block : {sl.hole->x, sl.hole->d, sl.hole->s}) problem_.SetParameterBlockConstant(block);
    }
    manifold_.reset(UnitAxisPlus::Create());
    for (int i : parts_) {
      ComponentState& s = state_.parts[i];
      bool is_bar = IsLink(t.components[i].kind);
      bool is_crank = std::any_of(cranks_.begin(), cranks_.end(), [&](const Crank& k) { return k.pin == i; });
      if (is_crank || !problem_.HasParameterBlock(s.x)) continue;
      anchors_.emplace_back(new ProximalAnchor<3>(anchor_.parts[i].x, 1e-3));
      problem_.AddResidualBlock(anchors_.back().get(), nullptr, s.x);
      anchors_.emplace_back(new ceres::AutoDiffCostFunction<AlongAxisAnchor, 1, 3>(
          new AlongAxisAnchor{d.position(i), d.axis(cranks_.front().pin)}));
      problem_.AddResidualBlock(anchors_.back().get(), nullptr, s.x);
      if (is_bar) {
        anchors_.emplace_back(new ProximalAnchor<3>(anchor_.parts[i].d, 1e-3));
        problem_.AddResidualBlock(anchors_.back().get(), nullptr, s.d);
        problem_.SetManifold(s.d, manifold_.get());
      }
    }
    // Everything else in these terms holds still: frame pins, the pins' axes, every size.
    for (int i = 0; i < n; ++i) {
      ComponentState& s = state_.parts[i];
      bool variable = moving[i] && std::none_of(cranks_.begin(), cranks_.end(), [&](const Crank& k) { return k.pin == i; });
      auto hold = [&](double* block, bool keep) {
        if (keep && problem_.HasParameterBlock(block)) problem_.SetParameterBlockConstant(block);
      };
      hold(s.x, !variable);
      hold(s.d, !variable || !IsLink(t.components[i].kind));
      hold(s.s, true);
    }
  }
  bool empty() const { return cranks_.empty(); }
  const std::vector<int>& parts() const { return parts_; }

  // The closure moves links in the planes normal to the first crank pin and holds every pin's
  // axis: a pin of the linkage (moving, or a pivot in the frame) that is not parallel to it would
  // bind. Names the first such pin ("" when the linkage is planar).
  std::string NonPlanarPin(const MechanismTemplate& t) const {
    if (cranks_.empty()) return "";
    Eigen::Vector3d axis = state_.axis(cranks_.front().pin).normalized();
    std::set<int> pins;
    for (const auto& k : cranks_) pins.insert(k.pin);
    for (const auto& j : joints_) pins.insert(j.pin);
    for (int p : pins) {
      double off = std::asin(std::min(1.0, axis.cross(state_.axis(p).normalized()).norm()));
      if (off > kPlanarTolerance)
        return "pin '" + t.components[p].id + "' is " + FormatDegrees(off) + " degrees off the axis of crank pin '" +
               t.components[cranks_.front().pin].id +
               "': a linkage moves in a plane, so keep its pins parallel (PARALLEL connections)";
    }
    return "";
  }

  // Poses the linkage at the disks' angles; returns the joints that would not close ("" when
  // all did).
  std::string Solve(const std::vector<double>& angles) {
    for (const auto& k : cranks_) {
      ComponentState s = state_.parts[k.disk];
      s.s[slot::kPhase] = k.phase0 + angles[k.disk];
      // The pin keeps its offset along the disk's axis.
      double c[3];
      CrankPoint(s.x, s.d, s.s, c);
      for (int a = 0; a < 3; ++a) state_.parts[k.pin].x[a] = c[a] + k.offset * s.d[a];
    }
    anchor_.parts = state_.parts;
    ceres::Solver::Options o;
    // Each joint ties two links: the Jacobian is sparse, and a dense QR of WIND-UP's 30 links
    // took 60 % of its simulation (5.4 s; 1.9 s sparse, the same poses to 1e-12 mm).
    o.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    o.max_num_iterations = 100;
    o.function_tolerance = 1e-14;
    o.gradient_tolerance = 1e-14;
    o.parameter_tolerance = 1e-14;
    Design before = state_;
    ceres::Solver::Summary summary;
    ceres::Solve(o, &problem_, &summary);
    // Again from where it landed: the pull towards the last pose then costs nothing, so the
    // joints close to the solver's precision instead of to weight^2 times the step.
    anchor_.parts = state_.parts;
    ceres::Solve(o, &problem_, &summary);
    std::string open;
    bool finite = true;
    for (int i : parts_)
      for (int k = 0; k < 3; ++k) finite = finite && std::isfinite(state_.parts[i].x[k]) && std::isfinite(state_.parts[i].d[k]);
    for (const auto& j : joints_) {
      const ComponentState &p = state_.parts[j.pin], &b = state_.parts[j.bar];
      double r[4];
      BarOnPin{j.end, 0}(p.x, p.d, p.s, b.x, b.d, b.s, r);
      double worst = 0;
      for (double v : r) worst = std::max(worst, std::abs(v));
      if (!finite || worst > kClosureToleranceMm) open += (open.empty() ? "" : "; ") + j.name;
    }
    for (const auto& sl : sliders_) {
      const ComponentState &board = state_.parts[sl.board], &rod = state_.parts[sl.rod];
      double r[4], line[2];
      RodThroughBoard{0}(board.x, board.d, board.s, rod.x, rod.d, rod.s, r);
      PointOnLine{0, slot::kLength}(rod.x, rod.d, sl.hole->x, sl.hole->d, sl.hole->s, line);
      double worst = std::max({std::abs(r[0]), std::abs(r[1]), std::abs(r[3]), std::abs(line[0]), std::abs(line[1])});
      if (!finite || worst > kClosureToleranceMm) open += (open.empty() ? "" : "; ") + sl.name;
    }
    // A pose that does not close is never kept: the linkage stays at the last one that did.
    if (!open.empty()) {
      state_.parts = before.parts;
      return open;
    }
    for (const auto& h : handles_) {
      const ComponentState& link = state_.parts[h.link];
      for (int k = 0; k < 3; ++k) state_.parts[h.handle].x[k] = link.x[k] + link.d[k] * (h.end * link.s[slot::kBarLength] * 0.5);
    }
    return open;
  }
  const ComponentState& state(int i) const { return state_.parts[i]; }

 private:
  struct Crank {
    int pin, disk;
    double phase0, offset;  // offset: of the pin's centre along the disk's axis (mm)
  };
  struct Joint {
    int bar, pin;
    double end;
    std::string name;
  };
  struct Slider {
    int rod, board;
    std::string name;
    std::unique_ptr<ComponentState> hole;  // fixed in the frame; its blocks stay put
  };
  struct Handle {
    int handle, link;
    double end;
  };
  static ceres::Problem::Options ProblemOptions() {
    ceres::Problem::Options o;
    o.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    o.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    return o;
  }
  Design state_, anchor_;
  std::vector<Crank> cranks_;
  std::vector<Joint> joints_;
  std::vector<Slider> sliders_;
  std::vector<Handle> handles_;
  std::vector<int> parts_;
  ceres::Problem problem_;
  std::vector<std::unique_ptr<ceres::CostFunction>> costs_, anchors_;
  std::unique_ptr<ceres::Manifold> manifold_;
};

// 2 atan(k tan(x / 2)), continued across x = pi (2n + 1) so that it grows with x.
double HalfAngleMap(double x, double k) {
  return 2 * std::atan(k * std::tan(0.5 * x)) + 2 * M_PI * std::round(x / (2 * M_PI));
}

// How far each part turns about its own axis when the driven axle turns by start (radians), and
// which parts the gear train reaches (known). Mounts turn with their axle (the sign flips when a
// part's axis points the other way); an external spur mesh turns the other way in the ratio of
// the teeth, and so does a bevel pair with both axes towards the apex (their pitch points move
// together). Identical elliptic gears follow their rolling law (EllipticGearMesh): b's contact
// angle beta follows a's alpha = alpha0 - turn_a by tan(beta / 2) = -s k tan(alpha / 2), and b
// turns by beta(alpha0) - beta(alpha); with exact_elliptic false they count one turn for one
// turn, their mean ratio.
std::vector<double> PropagateTurns(const MechanismTemplate& t, const Design& d, int axle, double start,
                                   bool exact_elliptic, std::vector<char>* known_out) {
  int n = static_cast<int>(t.components.size());
  std::vector<double> turn(n, 0);
  std::vector<char> known(n, 0);
  std::queue<int> open;
  auto set = [&](int i, double a) {
    if (known[i]) return;
    known[i] = 1, turn[i] = a, open.push(i);
  };
  set(axle, start);
  while (!open.empty()) {
    int i = open.front();
    open.pop();
    for (const auto& c : t.connections) {
      if (c.a != i && c.b != i) continue;
      int j = c.a == i ? c.b : c.a;
      const ConnectionRule* rule = RuleOf(t, c);
      if (!rule) continue;
      double same_way = d.axis(i).dot(d.axis(j)) < 0 ? -1 : 1;
      const TurnTransfer how = rule->turn;
      if (how == TurnTransfer::kWithAxle) set(j, same_way * turn[i]);
      if (how == TurnTransfer::kSpurRatio || how == TurnTransfer::kBevelRatio) {
        double ratio = d.parts[i].s[slot::kTeeth] / d.parts[j].s[slot::kTeeth];
        set(j, (how == TurnTransfer::kSpurRatio ? -same_way : -1) * turn[i] * ratio);
      }
      if (how == TurnTransfer::kEllipticRoll && !exact_elliptic) set(j, -same_way * turn[i]);
      if (how == TurnTransfer::kEllipticRoll && exact_elliptic) {
        const ComponentState &A = d.parts[i], &B = d.parts[j];
        double alpha0, beta0;
        EllipticContactAngles(A.x, A.d, A.s, B.x, B.d, B.s, &alpha0, &beta0);
        (void)beta0;  // equal to beta(alpha0) in a valid design (EllipticGearMesh r[6])
        double e = A.s[slot::kEccentricity], k = (1 - e) / (1 + e);
        auto beta = [&](double alpha) { return -same_way * HalfAngleMap(alpha, k); };
        set(j, beta(alpha0) - beta(alpha0 - turn[i]));
      }
    }
  }
  if (known_out) *known_out = known;
  return turn;
}

// Spin rates (radians per driver radian, about each component's own axis): the gear train's
// (elliptic pairs at their mean ratio), and wheels on the ground rolling at the ground speed of
// the driven ones.
std::vector<double> SpinRates(const MechanismTemplate& t, const Design& d, int axle) {
  int n = static_cast<int>(t.components.size());
  std::vector<char> known;
  std::vector<double> rate = PropagateTurns(t, d, axle, 1, false, &known);
  auto set = [&](int i, double w) {
    if (known[i]) return;
    known[i] = 1, rate[i] = w;
  };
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
      if (c.b != ground || !IsJoint(t, c, cogform::Joint::kWheelOnGround)) continue;
      int w = c.a;
      if (known[w]) continue;
      set(w, sign * speed / d.parts[w].s[slot::kRadius]);
    }
  return rate;
}

// Each component's turn at a driver input, exactly; rolling wheels at their constant rates.
std::vector<double> GearAngles(const MechanismTemplate& t, const Design& d, int axle, double input,
                               const std::vector<double>& rates) {
  std::vector<char> known;
  std::vector<double> angle = PropagateTurns(t, d, axle, input, true, &known);
  for (size_t i = 0; i < angle.size(); ++i)
    if (!known[i]) angle[i] = rates[i] * input;
  return angle;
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

// The unconnected pairs whose clearance the motion check measures (the solver's COLLISION measure
// without d_gap), found per pose by a broad phase: a 10,000-part template has 50M pairs.
class MotionPairs {
 public:
  MotionPairs(const MechanismTemplate& t, const Design& design)
      : t_(t), samples_(CollisionSamples(t, design)), connected_(t) {
    const int n = static_cast<int>(t.components.size());
    reach_.resize(n);
    for (int i = 0; i < n; ++i) {
      // Its sizes do not change in a motion.
      reach_[i] = ReachDistance(t.components[i].kind, SampleReachOf(*samples_[i]), design.parts[i].s);
      (std::isfinite(reach_[i]) ? bounded_ : unbounded_).push_back(i);
    }
  }

  // Every unconnected pair (a < b, in order) whose reach balls at d are at most `beat` apart: a
  // proxy lies within the ball of its reach and a signed distance is at least the distance to
  // that ball, so no other pair's clearance is below beat. Half-spaces are never far.
  std::vector<std::pair<int, int>> Within(const Design& d, double beat) const {
    const int n = static_cast<int>(t_.components.size());
    std::vector<Eigen::Vector3d> centre(n);
    for (int i = 0; i < n; ++i) centre[i] = d.position(i);
    std::vector<std::pair<int, int>> out;
    auto add = [&](int a, int b) {
      if (!connected_.Contains(a, b)) out.push_back({std::min(a, b), std::max(a, b)});
    };
    SweepAndPrune(bounded_, centre, reach_, beat, [&](int a, int b) {
      if (!((centre[a] - centre[b]).norm() - reach_[a] - reach_[b] > beat)) add(a, b);
    });
    for (size_t u = 0; u < unbounded_.size(); ++u) {
      for (int b : bounded_) add(unbounded_[u], b);
      for (size_t v = u + 1; v < unbounded_.size(); ++v) add(unbounded_[u], unbounded_[v]);
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  // The pair's clearance at d (mm); slacks: every sample's.
  double Clearance(int a, int b, const Design& d, std::vector<double>* slacks) const {
    CollisionPair pair = MakeCollisionPair(t_, a, b, samples_);
    pair.gap = 0;
    const ComponentState &A = d.parts[a], &B = d.parts[b];
    const double* blocks[6] = {A.x, A.d, A.s, B.x, B.d, B.s};
    slacks->resize(pair.num_residuals());
    pair.Slacks(blocks, slacks->data());
    double worst = 1e300;
    for (double v : *slacks) worst = std::min(worst, v);
    return worst;
  }

 private:
  const MechanismTemplate& t_;
  std::vector<SampleSet> samples_;
  ConnectedSet connected_;
  std::vector<double> reach_;
  std::vector<int> bounded_, unbounded_;
};

// The link a handle is FIXed to (-1: none).
int LinkOfHandle(const MechanismTemplate& t, int handle) {
  for (const auto& c : t.connections)
    if (c.a == handle && IsJoint(t, c, cogform::Joint::kHandleAtEnd)) return c.b;
  return -1;
}

// Where a segmented part is at one pose: its carrying link's turn, and its handle's position.
// carriers: per part, the link its first handle sits on (-1: none).
void RecordPartPoses(const MechanismTemplate& t, const Design& design, const Design& posed, int sample,
                     const ShapeSegmentation& seg, const std::vector<int>& carriers, std::vector<PartMotion>* motions) {
  for (size_t k = 0; k < seg.parts.size(); ++k) {
    const ShapePart& part = seg.parts[k];
    PartMotion& m = (*motions)[k];
    int h = part.handles[0], link = carriers[k];
    Eigen::Quaterniond R = Eigen::Quaterniond::Identity();
    if (link >= 0) R = Eigen::Quaterniond::FromTwoVectors(design.axis(link), posed.axis(link));
    Eigen::Vector3d at = posed.position(h);
    m.rotation.push_back(R);
    m.handle.push_back(at);
    for (size_t j = 1; j < part.handles.size(); ++j) {
      int g = part.handles[j];
      double off = (m.At(static_cast<int>(m.handle.size()) - 1, design.position(g)) - posed.position(g)).norm();
      if (off > m.handle_spread_mm) m.handle_spread_mm = off, m.spread_sample = sample, m.spread_handle = t.components[g].id;
    }
  }
}

}  // namespace

Design PoseAt(const MechanismTemplate& t, const Design& d, const DriverRun& run, double input, int sample) {
  Design posed = d;
  if (sample >= 0 && sample < static_cast<int>(run.linkage_states.size()))
    for (size_t k = 0; k < run.linkage_parts.size(); ++k) posed.parts[run.linkage_parts[k]] = run.linkage_states[sample][k];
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
  std::optional<MotionPairs> pairs;
  if (options.check_motion) pairs.emplace(t, design);
  // Measuring every pair (skip_far_pairs off) is the tests' reference for the broad phase.
  const std::vector<std::pair<int, int>> every_pair =
      options.check_motion && !options.skip_far_pairs ? UnconnectedPairs(t) : std::vector<std::pair<int, int>>{};

  for (size_t k = 0; k < t.drivers.size(); ++k) {
    const Driver& driver = t.drivers[k];
    DriverRun run;
    run.driver = static_cast<int>(k);
    run.component = t.components[driver.component].id;
    run.role = driver.role;
    int axle = DrivenAxle(t, driver.component);
    if (axle < 0) return MakeError(t.source + ": driver '" + run.component + "' is not FIXed to an axle it could turn");
    int n = options.samples;
    std::unique_ptr<LinkageClosure> linkage;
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
      linkage = std::make_unique<LinkageClosure>(t, design, run.spin_rates);
      std::string bent = linkage->NonPlanarPin(t);
      if (!bent.empty()) return MakeError(t.source + ": driver '" + run.component + "': " + bent);
      for (size_t i = 0; i < t.components.size(); ++i) {
        bool in_linkage = std::count(linkage->parts().begin(), linkage->parts().end(), static_cast<int>(i)) > 0;
        if (in_linkage) {
          run.moved.push_back(static_cast<int>(i));
          if (const char* traced = KindInfo(t.components[i].kind).linkage_trace; *traced)
            run.trajectories.push_back({t.components[i].id, traced, {}, false});
          continue;
        }
        if (run.spin_rates[i] == 0) continue;
        run.moved.push_back(static_cast<int>(i));
        if (const char* traced = KindInfo(t.components[i].kind).spin_trace; *traced)
          run.trajectories.push_back({t.components[i].id, traced, {}, false});
      }
    }
    for (int i : run.moved)
      if (!KindInfo(t.components[i].kind).simulated)
        return MakeError(t.source + ": driver '" + run.component + "' moves '" + t.components[i].id +
                         "', a part this build cannot simulate yet");

    std::vector<int> moved_inside;
    for (int i : run.moved)
      if (t.components[i].is_inside) moved_inside.push_back(i);
    std::optional<ContainmentOverMotion> containment;
    if (shape && !moved_inside.empty()) containment.emplace(t, *shape, design, moved_inside);
    bool has_linkage = linkage && !linkage->empty();
    bool poses_change = driver.role == "steer" || has_linkage;
    if (has_linkage) run.linkage_parts = linkage->parts();
    // The parts PoseAt moves: the linkage's, and for a steering run everything it turns.
    std::vector<char> carried(t.components.size(), 0);
    for (int i : run.linkage_parts) carried[i] = 1;
    if (driver.role == "steer")
      for (int i : run.moved) carried[i] = 1;
    std::vector<int> carriers;
    if (options.segmentation)
      for (const ShapePart& part : options.segmentation->parts) {
        carriers.push_back(LinkOfHandle(t, part.handles[0]));
        PartMotion m;
        m.part = part.name;
        m.carried_by = t.components[part.handles[0]].id;
        m.handle_at_design = design.position(part.handles[0]);
        run.parts.push_back(std::move(m));
      }
    bool locked = false;
    std::vector<double> slacks;  // one pair's, reused
    for (size_t s = 0; s < run.inputs.size(); ++s) {
      double input = run.inputs[s];
      std::vector<double> angles =
          driver.role == "steer" ? std::vector<double>(t.components.size(), 0) : GearAngles(t, design, axle, input, run.spin_rates);
      run.spin_angles.push_back(angles);
      if (has_linkage) {
        // After a lock-up the linkage stays where it jammed.
        if (!locked) {
          std::string open = linkage->Solve(angles);
          if (!open.empty()) {
            locked = true;
            run.lockups.push_back({static_cast<int>(s), "the linkage cannot follow the crank here: " + open});
          }
        }
        std::vector<ComponentState> states;
        for (int i : run.linkage_parts) states.push_back(linkage->state(i));
        if (!run.linkage_states.empty() && !locked)
          for (size_t k = 0; k < states.size(); ++k) {
            int i = run.linkage_parts[k];
            if (!IsLink(t.components[i].kind)) continue;
            Eigen::Vector3d a(states[k].d[0], states[k].d[1], states[k].d[2]);
            const double* p = run.linkage_states.back()[k].d;
            if (a.dot(Eigen::Vector3d(p[0], p[1], p[2])) < std::cos(M_PI / 4))
              run.branch_changes.push_back({static_cast<int>(s), t.components[i].id + " turned more than 45 degrees in one step"});
          }
        run.linkage_states.push_back(std::move(states));
      }
      Design posed = PoseAt(t, design, run, input, has_linkage ? static_cast<int>(s) : -1);
      if (options.segmentation) RecordPartPoses(t, design, posed, static_cast<int>(s), *options.segmentation, carriers, &run.parts);
      for (auto& traj : run.trajectories) {
        int i = t.IndexOf(traj.component);
        const ComponentState& st = posed.parts[i];
        if (traj.point == "centre")
          traj.points.push_back(Eigen::Vector3d(st.x[0], st.x[1], st.x[2]));
        else if (traj.point == "end+")
          traj.points.push_back(Eigen::Vector3d(st.x[0], st.x[1], st.x[2]) +
                                0.5 * st.s[slot::kBarLength] * Eigen::Vector3d(st.d[0], st.d[1], st.d[2]));
        else
          traj.points.push_back(traj.point == "contact" ? ContactPoint(st)
                                                        : RimPoint(st, st.s[slot::kRadius], angles[i]));
      }
      // Spinning parts are round, so their clearances only change when something is carried;
      // and a pair of which neither part is carried keeps its first clearance.
      if (!options.check_motion || (!poses_change && s > 0)) continue;
      // The pairs that may beat the least clearance so far. Before any was measured, the pairs
      // within a first guess, doubled until one of them is measured below it: then none farther
      // out can be less, and every pair as close as the least is among them, in pair order.
      auto measure = [&](const std::vector<std::pair<int, int>>& candidates) {
        for (auto [a, b] : candidates) {
          if (s > 0 && !carried[a] && !carried[b]) continue;
          double c = pairs->Clearance(a, b, posed, &slacks);
          if (c < run.worst_clearance_mm)
            run.worst_clearance_mm = c, run.worst_sample = static_cast<int>(s), run.worst_a = t.components[a].id,
            run.worst_b = t.components[b].id;
        }
      };
      if (!options.skip_far_pairs) {
        measure(every_pair);
      } else if (run.worst_clearance_mm < 1e299) {
        measure(pairs->Within(posed, run.worst_clearance_mm));
      } else {
        for (double guess = 16 + result.d_gap;; guess *= 4) {
          run.worst_clearance_mm = 1e300;
          measure(pairs->Within(posed, guess));
          if (run.worst_clearance_mm <= guess || guess > 1e12) break;
        }
      }
      if (containment && poses_change && containment->Check(posed))
        run.worst_containment_margin_mm = containment->min_margin_mm(), run.worst_containment_sample = static_cast<int>(s),
        run.worst_contained = containment->worst_component();
    }
    for (auto& traj : run.trajectories)
      // Closed within 0.1 micrometre: linkage poses are solved to about 1e-6 mm.
      traj.is_closed = traj.points.size() > 2 && (traj.points.back() - traj.points.front()).norm() < 1e-4;
    if (run.worst_clearance_mm < result.worst_clearance_mm)
      result.worst_clearance_mm = run.worst_clearance_mm, result.worst_run = static_cast<int>(k);
    result.runs.push_back(std::move(run));
  }
  return result;
}

}  // namespace cogform
