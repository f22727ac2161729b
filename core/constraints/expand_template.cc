#include "constraints/expand_template.h"

#include <algorithm>
#include <cstdio>
#include <deque>
#include <map>
#include <set>
#include <tuple>

#include "constraints/at_axle_end.h"
#include "constraints/axle_capacity.h"
#include "constraints/collision_pair.h"
#include "constraints/connected_set.h"
#include "constraints/containment.h"
#include "constraints/bar_on_pin.h"
#include "constraints/bevel_gear_mesh.h"
#include "constraints/crank_pin.h"
#include "constraints/elliptic_gear_mesh.h"
#include "constraints/gear_mesh.h"
#include "constraints/handle_at_end.h"
#include "constraints/rod_through_board.h"
#include "constraints/gear_module.h"
#include "constraints/linear_speed.h"
#include "constraints/scalar_ratio.h"
#include "constraints/midplane_symmetry.h"
#include "constraints/part_side.h"
#include "constraints/parallel_axes.h"
#include "constraints/perpendicular_axes.h"
#include "constraints/point_on_axis.h"
#include "constraints/point_on_line.h"
#include "constraints/scalar_at_least.h"
#include "constraints/scalar_within_bounds.h"
#include "constraints/exclusion.h"
#include "constraints/user_placement.h"
#include "constraints/wheel_on_ground.h"
#include "model/connection_catalogue.h"

namespace cogform {
namespace {

using K = ComponentKind;

BlockRef X(int c) { return {c, Block::kPosition}; }
BlockRef D(int c) { return {c, Block::kAxis}; }
BlockRef S(int c) { return {c, Block::kScalars}; }

// A term whose solve and check cost functions are the same (no inequality inside).
ConstraintTerm Term(std::string name, std::string functor, ConstraintCategory cat,
                    std::vector<int> comps, ceres::CostFunction* cost, std::vector<BlockRef> blocks,
                    std::string json_path = "") {
  ConstraintTerm t;
  t.name = std::move(name);
  t.functor = std::move(functor);
  t.category = cat;
  t.components = std::move(comps);
  t.cost.reset(cost);
  t.check = t.cost;
  t.blocks = std::move(blocks);
  t.json_path = std::move(json_path);
  return t;
}

// A term with hinges: make(slack) builds its cost function; the solver gets kSolverSlack.
template <typename Make>
ConstraintTerm HingeTerm(std::string name, std::string functor, ConstraintCategory cat, std::vector<int> comps,
                         Make make, std::vector<BlockRef> blocks, std::string json_path = "") {
  ConstraintTerm t = Term(std::move(name), std::move(functor), cat, std::move(comps), make(kSolverSlack),
                          std::move(blocks), std::move(json_path));
  t.check.reset(make(0.0));
  return t;
}

}  // namespace

Result<std::vector<std::pair<int, int>>> FindGearTrain(const MechanismTemplate& t, int motor, int wheel) {
  int start = AxleOf(t, motor), goal = AxleOf(t, wheel);
  const std::string& m = t.components[motor].id;
  const std::string& w = t.components[wheel].id;
  if (start < 0) return MakeError(t.source + ": driver '" + m + "' is not FIX to an axle");
  if (goal < 0) return MakeError(t.source + ": wheel '" + w + "' is not mounted on an axle");
  // Breadth-first over axles; an edge is a meshing pair between gears on two axles.
  std::map<int, std::pair<int, std::pair<int, int>>> came_from;  // axle -> (previous axle, pair)
  std::deque<int> queue{start};
  came_from[start] = {-1, {-1, -1}};
  while (!queue.empty()) {
    int axle = queue.front();
    queue.pop_front();
    if (axle == goal) break;
    for (const auto& c : t.connections) {
      const ConnectionRule* rule = RuleOf(t, c);
      if (!rule || (rule->turn != TurnTransfer::kSpurRatio && rule->turn != TurnTransfer::kBevelRatio)) continue;
      for (auto [g1, g2] : {std::pair{c.a, c.b}, std::pair{c.b, c.a}}) {
        if (AxleOf(t, g1) != axle) continue;
        int next = AxleOf(t, g2);
        if (next < 0 || came_from.count(next)) continue;
        came_from[next] = {axle, {g1, g2}};
        queue.push_back(next);
      }
    }
  }
  if (!came_from.count(goal))
    return MakeError(t.source + ": no gear train connects driver '" + m + "' to wheel '" + w + "'");
  std::vector<std::pair<int, int>> pairs;
  for (int a = goal; came_from[a].first >= 0; a = came_from[a].first) pairs.push_back(came_from[a].second);
  std::reverse(pairs.begin(), pairs.end());
  return pairs;
}

Result<std::vector<ConstraintTerm>> ExpandHardConstraints(const MechanismTemplate& t) {
  std::vector<ConstraintTerm> out;
  const auto mech = ConstraintCategory::kMechanical;
  const auto func = ConstraintCategory::kFunctional;
  const double eps = 1e-3;  // smallest size, mm

  // Unary validity.
  for (size_t i = 0; i < t.components.size(); ++i) {
    const auto& c = t.components[i];
    int ci = static_cast<int>(i);
    if (c.kind == K::kGroundPlane) continue;
    for (size_t s = 0; s < KindInfo(c.kind).scalars.size(); ++s) {
      if (IsGear(c.kind) && static_cast<int>(s) == slot::kTeeth) {
        double min_teeth = t.fabrication.min_teeth;
        out.push_back(HingeTerm(c.id + ": teeth >= " + std::to_string(static_cast<int>(min_teeth)), "scalar_at_least", mech,
                                {ci}, [&](double sl) { return ScalarAtLeast::Create(slot::kTeeth, min_teeth, sl); }, {S(ci)},
                                c.json_path));
      } else if (HasPhase(c.kind) && static_cast<int>(s) == slot::kPhase) {
        continue;  // an angle: any value
      } else {
        out.push_back(HingeTerm(c.id + ": " + KindInfo(c.kind).scalars[s] + " > 0", "scalar_at_least", mech, {ci},
                                [&](double sl) { return ScalarAtLeast::Create(static_cast<int>(s), eps, sl); }, {S(ci)},
                                c.json_path));
      }
    }
    for (size_t s = 0; s < KindInfo(c.kind).scalars.size(); ++s) {
      const ScalarBound& b = c.bounds[s];
      if (b.is_fixed() || (b.lo < -1e299 && b.hi > 1e299)) continue;
      char range[64];
      std::snprintf(range, sizeof range, " in [%g, %g]", b.lo, b.hi);
      out.push_back(HingeTerm(c.id + ": " + KindInfo(c.kind).scalars[s] + range, "scalar_within_bounds", mech, {ci},
                              [&](double sl) { return ScalarWithinBounds::Create(static_cast<int>(s), b.lo, b.hi, sl); },
                              {S(ci)}, c.json_path));
    }
    if (IsGear(c.kind))
      out.push_back(Term(c.id + ": pitch radius = module * teeth / 2", "gear_module", mech, {ci},
                         GearModule::Create(), {S(ci)}, c.json_path));
  }
  // Axle capacity: everything mounted on an axle fits along it.
  for (size_t i = 0; i < t.components.size(); ++i) {
    if (t.components[i].kind != K::kAxle) continue;
    std::vector<int> mounted;
    for (const auto& c : t.connections)
      if (c.b == static_cast<int>(i) && (c.type == ConnectionType::kFix || c.type == ConnectionType::kSlide) &&
          MountsOnAxle(t.components[c.a].kind))
        mounted.push_back(c.a);
    if (mounted.size() < 2) continue;
    int ai = static_cast<int>(i);
    std::vector<BlockRef> blocks{S(ai)};
    std::vector<int> comps{ai};
    for (int m : mounted) blocks.push_back(S(m)), comps.push_back(m);
    int n = static_cast<int>(mounted.size());
    double gap = t.fabrication.min_gap;
    out.push_back(HingeTerm(t.components[i].id + ": long enough for its " + std::to_string(n) + " parts", "axle_capacity",
                            mech, comps, [&](double sl) { return AxleCapacity::Create(n, gap, sl); }, blocks,
                            t.components[i].json_path));
  }
  // Binary: the connections, each as its entry of the catalogue says.
  for (const auto& c : t.connections) {
    const auto& a = t.components[c.a];
    const auto& b = t.components[c.b];
    const ConnectionRule* rule = RuleOf(t, c);
    if (!rule) return MakeError(c.json_path + ": " + ConnectionProblem(c.type, a.kind, b.kind, c.at));
    std::string name = std::string(ConnectionTypeName(c.type)) + " " + a.id + " / " + b.id;
    const double end = c.at == "end+" ? 1 : -1;
    auto on_axis = [&](double k, int length_slot, double margin, const std::string& what) {
      out.push_back(HingeTerm(name + ": " + what, "point_on_axis", mech, {c.b, c.a},
                              [&](double sl) { return PointOnAxis::Create(k, length_slot, margin, sl); },
                              {X(c.b), D(c.b), S(c.b), X(c.a), D(c.a), S(c.a)}, c.json_path));
    };
    auto parallel = [&](const std::string& what) {
      out.push_back(Term(name + ": " + what, "parallel_axes", mech, {c.a, c.b}, ParallelAxes::Create(),
                         {D(c.a), D(c.b)}, c.json_path));
    };
    switch (rule->joint) {
      case Joint::kPinsParallel:
        parallel("the linkage's pins stay parallel");
        break;
      case Joint::kSpurMesh:
        out.push_back(Term(name + ": gears mesh", "gear_mesh", mech, {c.a, c.b}, GearMesh::Create(),
                           {X(c.a), D(c.a), S(c.a), X(c.b), D(c.b), S(c.b)}, c.json_path));
        break;
      case Joint::kEllipticMesh:
        out.push_back(Term(name + ": elliptic gears roll about their foci", "elliptic_gear_mesh", mech, {c.a, c.b},
                           EllipticGearMesh::Create(), {X(c.a), D(c.a), S(c.a), X(c.b), D(c.b), S(c.b)}, c.json_path));
        break;
      case Joint::kBevelMesh:
        out.push_back(Term(name + ": bevel gears mesh at a shared apex", "bevel_gear_mesh", mech, {c.a, c.b},
                           BevelGearMesh::Create(), {X(c.a), D(c.a), S(c.a), X(c.b), D(c.b), S(c.b)}, c.json_path));
        break;
      case Joint::kWheelOnGround:
        out.push_back(Term(name + ": wheel on the ground", "wheel_on_ground", mech, {c.a, c.b}, WheelOnGround::Create(),
                           {X(c.a), D(c.a), S(c.a), X(c.b), D(c.b)}, c.json_path));
        break;
      case Joint::kPinOnCrank:
        out.push_back(HingeTerm(name + ": on the crank", "crank_pin", mech, {c.b, c.a},
                                [&](double sl) { return CrankPin::Create(sl); },
                                {X(c.b), D(c.b), S(c.b), X(c.a), D(c.a), S(c.a)}, c.json_path));
        break;
      case Joint::kHandleAtEnd:
        out.push_back(Term(name + ": at the " + c.at, "handle_at_end", mech, {c.b, c.a}, HandleAtEnd::Create(end),
                           {X(c.b), D(c.b), S(c.b), X(c.a)}, c.json_path));
        break;
      case Joint::kRodThroughBoard:
        out.push_back(HingeTerm(name + ": slides through the board", "rod_through_board", mech, {c.b, c.a},
                                [&](double sl) { return RodThroughBoard::Create(sl); },
                                {X(c.b), D(c.b), S(c.b), X(c.a), D(c.a), S(c.a)}, c.json_path));
        break;
      case Joint::kLinkOnPin:
        out.push_back(HingeTerm(name + ": " + c.at + " on the pin", "bar_on_pin", mech, {c.b, c.a},
                                [&](double sl) { return BarOnPin::Create(end, sl); },
                                {X(c.b), D(c.b), S(c.b), X(c.a), D(c.a), S(c.a)}, c.json_path));
        break;
      case Joint::kFixOnAxle:
      case Joint::kSlideOnAxle: {
        parallel("axes parallel");
        // Flush with an end already places the part within the axle; a span hinge on top would
        // sit exactly at its bound.
        if (c.at == "end+" || c.at == "end-") {
          out.push_back(Term(name + ": on the axle's line", "point_on_line", mech, {c.b, c.a},
                             PointOnLine::Create(0, slot::kLength), {X(c.b), D(c.b), X(c.a), D(c.a), S(c.a)},
                             c.json_path));
          out.push_back(Term(name + ": flush with the axle's " + c.at, "at_axle_end", mech, {c.b, c.a},
                             AtAxleEnd::Create(end), {X(c.b), D(c.b), S(c.b), X(c.a), S(c.a)}, c.json_path));
        } else {
          on_axis(0, slot::kLength, 1, "on the axle, within its length");
        }
        break;
      }
      case Joint::kMotorOnShaft:
        parallel("axes parallel");
        on_axis(1, slot::kLength, 0, "shaft leaves the motor's face");
        break;
      case Joint::kSteeringOnShaft:
        if (c.at == "center") {
          out.push_back(Term(name + ": beam across the shaft", "perpendicular_axes", mech, {c.a, c.b},
                             PerpendicularAxes::Create(), {D(c.a), D(c.b)}, c.json_path));
          on_axis(0, slot::kBeamLength, 0, "beam centre on the shaft");
        } else {
          parallel("axes parallel");
          on_axis(end, slot::kBeamLength, 0, "beam end carries the axle");
        }
        break;
    }
  }
  // Functional.
  for (const auto& f : t.functionals) {
    std::vector<std::string> ids;
    for (int p : f.parts) ids.push_back(t.components[p].id);
    switch (f.type) {
      case FunctionalType::kParallel:
        out.push_back(Term("parallel " + ids[0] + " / " + ids[1], "parallel_axes", func, f.parts,
                           ParallelAxes::Create(), {D(f.parts[0]), D(f.parts[1])}, f.json_path));
        break;
      case FunctionalType::kPerpendicular:
        out.push_back(Term("perpendicular " + ids[0] + " / " + ids[1], "perpendicular_axes", func, f.parts,
                           PerpendicularAxes::Create(), {D(f.parts[0]), D(f.parts[1])}, f.json_path));
        break;
      case FunctionalType::kCoaxial:
        out.push_back(Term("coaxial " + ids[0] + " / " + ids[1] + ": parallel", "parallel_axes", func, f.parts,
                           ParallelAxes::Create(), {D(f.parts[0]), D(f.parts[1])}, f.json_path));
        out.push_back(Term("coaxial " + ids[0] + " / " + ids[1] + ": on one line", "point_on_line", func, f.parts,
                           PointOnLine::Create(0, slot::kLength),
                           {X(f.parts[0]), D(f.parts[0]), X(f.parts[1]), D(f.parts[1]), S(f.parts[1])}, f.json_path));
        break;
      case FunctionalType::kMidplane:
        out.push_back(Term(ids[0] + " centred between " + ids[1] + " and " + ids[2], "midplane_symmetry", func,
                           f.parts, MidplaneSymmetry::Create(), {X(f.parts[0]), X(f.parts[1]), X(f.parts[2])},
                           f.json_path));
        break;
      case FunctionalType::kEqualScalar: {
        std::string scalar = KindInfo(t.components[f.parts[0]].kind).scalars[f.slot];
        out.push_back(Term(ids[0] + " " + scalar + " equal to " + ids[1] + "'s", "equal_scalar", func, f.parts,
                           ScalarRatio::Create(f.slot, f.slot, 1.0), {S(f.parts[0]), S(f.parts[1])}, f.json_path));
        break;
      }
      case FunctionalType::kProportional: {
        // Each member against the first: n - 1 linear terms, none of them redundant.
        const int ref = f.parts[0];
        const std::string ref_name = ids[0] + "'s " + KindInfo(t.components[ref].kind).scalars[f.slots[0]];
        for (size_t k = 1; k < f.parts.size(); ++k) {
          const int p = f.parts[k];
          const double ratio = f.values[k] / f.values[0];
          const std::string name = ids[k] + "'s " + KindInfo(t.components[p].kind).scalars[f.slots[k]] + " in proportion to " + ref_name;
          if (p == ref)
            out.push_back(Term(name, "scalar_ratio", func, {p}, ScalarRatioWithinPart::Create(f.slots[k], f.slots[0], ratio),
                               {S(p)}, f.json_path));
          else
            out.push_back(Term(name, "scalar_ratio", func, {p, ref}, ScalarRatio::Create(f.slots[k], f.slots[0], ratio),
                               {S(p), S(ref)}, f.json_path));
        }
        for (size_t k = 0; k < f.axis_pairs.size(); ++k) {
          const auto [a, b] = f.axis_pairs[k];
          const std::string name = t.components[b].id + "'s distance from " + t.components[a].id + "'s axis in proportion to " + ref_name;
          std::vector<int> parts = {a, b};
          if (ref != a && ref != b) parts.push_back(ref);
          out.push_back(Term(name, "axis_distance_ratio", func, parts,
                             AxisDistanceRatio::Create(f.slots[0], f.axis_values[k] / f.values[0]), {X(a), D(a), X(b), S(ref)},
                             f.json_path));
        }
        break;
      }
      case FunctionalType::kEqualLinearSpeed: {
        std::vector<std::vector<std::pair<int, int>>> trains;
        for (int w : f.parts) {
          auto train = FindGearTrain(t, f.driver, w);
          if (!train) return MakeError(train.error().message + " (" + f.json_path + ")");
          trains.push_back(*train);
        }
        // One block per part: a train names an idler twice and two trains share their first gears.
        auto train_of = [&](int w, const std::vector<std::pair<int, int>>& train, std::vector<int>* comps) {
          auto index = [&](int c) {
            auto it = std::find(comps->begin(), comps->end(), c);
            if (it != comps->end()) return static_cast<int>(it - comps->begin());
            comps->push_back(c);
            return static_cast<int>(comps->size()) - 1;
          };
          std::vector<int> out_train = {index(w)};
          for (auto [g1, g2] : train) {
            out_train.push_back(index(g1));
            out_train.push_back(index(g2));
          }
          return out_train;
        };
        auto blocks_of = [&](const std::vector<int>& comps) {
          std::vector<BlockRef> blocks;
          for (int c : comps) blocks.push_back(S(c));
          return blocks;
        };
        if (f.speed > 0) {
          for (size_t k = 0; k < f.parts.size(); ++k) {
            std::vector<int> comps;
            std::vector<int> a = train_of(f.parts[k], trains[k], &comps);
            out.push_back(Term(ids[k] + " rolls at " + std::to_string(f.speed) + " mm per motor radian", "linear_speed",
                               func, comps, LinearSpeed::Create(a, {}, f.speed, static_cast<int>(comps.size())),
                               blocks_of(comps), f.json_path));
          }
        } else {
          for (size_t k = 1; k < f.parts.size(); ++k) {
            std::vector<int> comps;
            std::vector<int> a = train_of(f.parts[k], trains[k], &comps);
            std::vector<int> b = train_of(f.parts[0], trains[0], &comps);
            out.push_back(Term(ids[k] + " rolls as fast as " + ids[0], "linear_speed", func, comps,
                               LinearSpeed::Create(a, b, 0, static_cast<int>(comps.size())), blocks_of(comps),
                               f.json_path));
          }
        }
        break;
      }
    }
  }
  return out;
}

std::vector<std::pair<int, int>> HandlesOnPins(const MechanismTemplate& t) {
  std::set<std::pair<int, int>> pairs;
  for (const auto& h : t.connections) {
    if (!IsJoint(t, h, Joint::kHandleAtEnd)) continue;
    for (const auto& c : t.connections)
      if (c.a == h.b && c.at == h.at && IsJoint(t, c, Joint::kLinkOnPin)) pairs.insert({h.a, c.b});
  }
  return {pairs.begin(), pairs.end()};
}

std::vector<std::pair<int, int>> ConnectedPairs(const MechanismTemplate& t) {
  std::set<std::pair<int, int>> connected;
  for (const auto& c : t.connections) {
    const ConnectionRule* rule = RuleOf(t, c);
    if (!rule || rule->joins) connected.insert({std::min(c.a, c.b), std::max(c.a, c.b)});
  }
  for (auto [h, p] : HandlesOnPins(t)) connected.insert({std::min(h, p), std::max(h, p)});
  return {connected.begin(), connected.end()};
}

std::vector<std::pair<int, int>> UnconnectedPairs(const MechanismTemplate& t) {
  const ConnectedSet connected(t);
  std::vector<std::pair<int, int>> pairs;
  int n = static_cast<int>(t.components.size());
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      if (!connected.Contains(a, b)) pairs.push_back({a, b});
  return pairs;
}

namespace {

SampleSet CollisionSamplesOf(const MechanismTemplate& t, const Design& design, int i) {
  double r, h;
  ProxyDimensions(t.components[i].kind, design.parts[i].s, &r, &h);
  return ShareSamples(MakeSamples(t.components[i].kind, 2 * h, r));
}

}  // namespace

std::vector<SampleSet> CollisionSamples(const MechanismTemplate& t, const Design& design) {
  std::vector<SampleSet> out;
  for (size_t i = 0; i < t.components.size(); ++i) out.push_back(CollisionSamplesOf(t, design, static_cast<int>(i)));
  return out;
}

CollisionPair MakeCollisionPair(const MechanismTemplate& t, int a, int b, const std::vector<SampleSet>& samples) {
  return CollisionPair{t.components[a].kind, t.components[b].kind, samples[a], samples[b], t.fabrication.min_gap, {}};
}

std::pair<int, int> CollisionTermOrder(const MechanismTemplate& t, int a, int b) {
  if (t.components[a].kind == K::kGroundPlane) return {b, a};
  return {a, b};
}

ConstraintTerm MakeCollisionTerm(const MechanismTemplate& t, int a, int b, const std::vector<SampleSet>& samples) {
  std::tie(a, b) = CollisionTermOrder(t, a, b);
  CollisionPair pair = MakeCollisionPair(t, a, b, samples);
  return HingeTerm("COLLISION " + t.components[a].id + " / " + t.components[b].id, "collision_pair",
                   ConstraintCategory::kCollision, {a, b},
                   [&](double sl) {
                     CollisionPair p = pair;
                     p.gap += sl;
                     return CollisionPair::Create(std::move(p));
                   },
                   {X(a), D(a), S(a), X(b), D(b), S(b)});
}

std::vector<ConstraintTerm> MakePartContainmentTerms(const MechanismTemplate& t, const Design& design,
                                                     const ShapeSegmentation& segmentation, const SdfGrid* grid,
                                                     double margin, double weight) {
  std::vector<ConstraintTerm> out, in_solid;
  auto term = [&](int i, const CutPlane& plane, double sign, std::string name) {
    double r, h;
    ProxyDimensions(t.components[i].kind, design.parts[i].s, &r, &h);
    PartSide side{{t.components[i].kind, MakeSamples(t.components[i].kind, 2 * h, r)}, {}, {}, margin, std::sqrt(weight)};
    for (int k = 0; k < 3; ++k) side.point[k] = plane.point[k], side.normal[k] = sign * plane.normal[k];
    ConstraintTerm ct = Term(std::move(name), "part_side", ConstraintCategory::kContainment, {i},
                             PartSide::Create(std::move(side)), {X(i), D(i), S(i)}, t.components[i].json_path);
    ct.is_hard = false;
    out.push_back(std::move(ct));
  };
  for (size_t c = 0; c < t.components.size(); ++c) {
    int i = static_cast<int>(c);
    if (t.components[i].kind == ComponentKind::kGroundPlane) continue;
    int own = segmentation.PartOfComponent(i);
    if (own >= 0) {
      const ShapePart& part = segmentation.parts[own];
      std::vector<CutPlane> planes = part.SolverPlanes();
      for (size_t k = 0; k < planes.size(); ++k) {
        std::string which = part.planes.empty() ? "its border" : "cut " + std::to_string(k + 1);
        term(i, planes[k], 1, t.components[i].id + " inside part " + part.name + " (" + which + ")");
      }
      if (grid && !t.components[i].is_inside) in_solid.push_back(MakeContainmentTerm(t, design, i, grid, margin, weight));
      continue;
    }
    if (!t.components[i].is_inside) continue;
    for (const ShapePart& part : segmentation.parts) {
      std::vector<CutPlane> planes = part.SolverPlanes();
      if (planes.empty()) continue;
      const CutPlane* farthest = nullptr;
      double out_by = -1e300;
      for (const CutPlane& plane : planes) {
        double d = -plane.normal.dot(design.position(i) - plane.point);
        if (d > out_by) out_by = d, farthest = &plane;
      }
      term(i, *farthest, -1, t.components[i].id + " out of part " + part.name);
    }
  }
  for (auto& term : in_solid) out.push_back(std::move(term));
  return out;
}

ConstraintTerm MakeContainmentTerm(const MechanismTemplate& t, const Design& design, int i,
                                   const SdfGrid* grid, double clearance, double weight) {
  double r, h;
  ProxyDimensions(t.components[i].kind, design.parts[i].s, &r, &h);
  Containment term{{t.components[i].kind, MakeSamples(t.components[i].kind, 2 * h, r)}, grid, clearance,
                   std::sqrt(weight)};
  ConstraintTerm ct = Term(t.components[i].id + " inside the shape", "containment", ConstraintCategory::kContainment,
                           {i}, Containment::Create(std::move(term)), {X(i), D(i), S(i)}, t.components[i].json_path);
  ct.is_hard = false;
  return ct;
}

namespace {
ConstraintTerm ExclusionTermOf(const MechanismTemplate& t, int i, std::vector<SampleCoefficients> samples, const SdfGrid* grid,
                               double clearance, double weight, const std::string& what, const std::string& functor) {
  Exclusion term{{t.components[i].kind, std::move(samples)}, grid, clearance, std::sqrt(weight)};
  ConstraintTerm ct = Term(t.components[i].id + what, functor, ConstraintCategory::kContainment, {i}, Exclusion::Create(std::move(term)),
                           {X(i), D(i), S(i)}, t.components[i].json_path);
  ct.is_hard = false;
  return ct;
}
}  // namespace

ConstraintTerm MakeExclusionTerm(const MechanismTemplate& t, const Design& design, int i, const SdfGrid* grid,
                                 double clearance, double weight) {
  double r, h;
  ProxyDimensions(t.components[i].kind, design.parts[i].s, &r, &h);
  return ExclusionTermOf(t, i, OutsideSamples(t.components[i].kind, 2 * h, r), grid, clearance, weight, " outside the shape",
                         "exclusion");
}

std::optional<ConstraintTerm> MakeFreeFaceExclusionTerm(const MechanismTemplate& t, const Design& design, int i,
                                                        const SdfGrid* grid, double clearance, double weight) {
  double r, h;
  ProxyDimensions(t.components[i].kind, design.parts[i].s, &r, &h);
  auto samples = FreeFaceSamples(t.components[i].kind, 2 * h, r, 1, FreeFace(t, design, i));
  if (samples.empty()) return std::nullopt;
  return ExclusionTermOf(t, i, std::move(samples), grid, clearance, weight, "'s free face outside the shape", "exclusion_free_face");
}

ConstraintTerm MakeUserTerm(const MechanismTemplate& t, const UserConstraint& u) {
  double target[3] = {u.target.x(), u.target.y(), u.target.z()};
  ConstraintTerm ct = Term(t.components[u.component].id + " placed by the user", "user_placement",
                           ConstraintCategory::kUser, {u.component},
                           UserPlacement::Create(target, std::sqrt(u.priority)), {X(u.component)});
  ct.is_hard = false;
  return ct;
}

}  // namespace cogform
