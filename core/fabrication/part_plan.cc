#include "fabrication/part_plan.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "model/connection_catalogue.h"

namespace cogform {
namespace {

using K = ComponentKind;
// Two poses of a point this close are the same (mm): parts the solver holds parallel to 1e-6 and
// turns by whole revolutions drift apart by about 1e-4 mm at 40 mm from the axis.
constexpr double kSameMotion = 1e-3;

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int Find(int i) { return parent[i] == i ? i : parent[i] = Find(parent[i]); }
};

// The largest distance between where two tracks put any of the points, over every pose (mm).
double TrackDistance(const MotionTrack& a, const MotionTrack& b, const std::vector<Eigen::Vector3d>& points) {
  double worst = 0;
  for (size_t r = 0; r < a.poses.size(); ++r)
    for (size_t s = 0; s < a.poses[r].size(); ++s)
      for (const auto& p : points) worst = std::max(worst, (a.poses[r][s] * p - b.poses[r][s] * p).norm());
  return worst;
}

// Turning about its own axis somewhere in the motion (a wheel rolling, a gear).
bool Spins(const MotionTrack& track, const Eigen::Vector3d& axis) {
  for (const auto& run : track.poses)
    for (const auto& T : run)
      if ((T.linear() * axis - axis).norm() < 1e-9 && Eigen::AngleAxisd(T.linear()).angle() > 1e-6) return true;
  return false;
}


}  // namespace

PartPlan PlanParts(const MechanismTemplate& t, const Design& d, const std::vector<SolidPlan>& solids,
                   const MotionTracks& tracks, const ShapeSegmentation* segmentation, const FabOptions& options,
                   double d_gap) {
  int n = static_cast<int>(t.components.size());
  PartPlan plan;
  std::vector<char> printed(n), free_spin(n), spins(n);
  std::vector<std::vector<Eigen::Vector3d>> axis_points(n);
  for (int i = 0; i < n; ++i) {
    printed[i] = solids[i].is_printed;
    free_spin[i] = HasFreeSpin(t.components[i].kind);
    // A handle is held at its centre only (HandleAtEnd): its own axis says nothing of its turn.
    axis_points[i] = {d.position(i)};
    if (t.components[i].kind != K::kHandle) axis_points[i].push_back(d.position(i) + d.axis(i).normalized());
    spins[i] = Spins(tracks.components[i], d.axis(i).normalized());
  }

  // Each set's defining member: one without a free spin, whose track is the set's motion (-1:
  // every member is round, and each may turn about its own axis).
  UnionFind sets(n);
  std::vector<int> defining(n);
  std::vector<std::vector<int>> members(n);
  for (int i = 0; i < n; ++i) defining[i] = free_spin[i] ? -1 : i, members[i] = {i};
  // Whether the two sets can be one rigid part: every member must move as the merged set's
  // reference does (a member with a spin of its own if there is one, else a round member the
  // simulation turns, else any), a round member only along its own axis.
  auto rotates = [&](int i) {
    for (const auto& run : tracks.components[i].poses)
      for (const auto& T : run)
        if (Eigen::AngleAxisd(T.linear()).angle() > 1e-9) return true;
    return false;
  };
  auto compatible = [&](int ra, int rb) {
    int ref = defining[ra] >= 0 ? defining[ra] : defining[rb];
    if (ref < 0)
      for (int root : {ra, rb})
        for (int m : members[root])
          if (ref < 0 && rotates(m)) ref = m;
    if (ref < 0) ref = members[ra].front();
    for (int root : {ra, rb})
      for (int m : members[root]) {
        std::vector<Eigen::Vector3d> pts = axis_points[m];
        if (!free_spin[m]) {
          Eigen::Vector3d off = d.axis(m).unitOrthogonal();
          pts.push_back(d.position(m) + off);
        }
        if (TrackDistance(tracks.components[m], tracks.components[ref], pts) > kSameMotion) return false;
      }
    return true;
  };
  auto join = [&](int a, int b) {
    int ra = sets.Find(a), rb = sets.Find(b);
    if (ra == rb || !compatible(ra, rb)) return false;
    sets.parent[rb] = ra;
    if (defining[ra] < 0) defining[ra] = defining[rb];
    members[ra].insert(members[ra].end(), members[rb].begin(), members[rb].end());
    members[rb].clear();
    return true;
  };

  // Fixed pairs, in order:
  //  0. what the template fixes rigidly: a crank pin in its disk, a handle on its link, a beam on
  //     its shaft, a mount on an axle that holds it still (a stub axle stays in its steering beam);
  //  1. mounts on axles that turn with them (a gear on its axle), when still possible (a wheel
  //     that rolls on a stub axle turns on it instead);
  //  2. a joint pin that moves and is still on its own joins its first link (a loose pin would fall
  //     out); pins that never move are pivots of the body, and links turn on every pin.
  // In kSeparate mode only the handles and the joint pins are fused; the rest is pressed together.
  std::vector<std::pair<int, int>> pairs[3];
  for (const auto& c : t.connections) {
    const ConnectionRule* rule = RuleOf(t, c);
    if (!rule || c.type != ConnectionType::kFix || !printed[c.a] || !printed[c.b]) continue;
    bool separate = options.assembly == AssemblyMode::kSeparate;
    if (rule->joint == Joint::kLinkOnPin) {
      pairs[2].push_back({c.a, c.b});
      continue;
    }
    if (rule->joint == Joint::kHandleAtEnd) {
      pairs[0].push_back({c.a, c.b});
      continue;
    }
    if (separate) continue;
    bool mount_on_axle = rule->joint == Joint::kFixOnAxle || rule->joint == Joint::kMotorOnShaft;
    if (mount_on_axle && spins[c.a]) pairs[1].push_back({c.a, c.b});
    else pairs[0].push_back({c.a, c.b});
  }
  for (int rank = 0; rank < 3; ++rank)
    for (auto [a, b] : pairs[rank]) {
      if (rank == 2) {
        // Pivots of the body stay in the body; in kSeparate mode a pin goes with one link only.
        int pin = b;
        if (tracks.components[pin].is_identity()) continue;
        if (options.assembly == AssemblyMode::kSeparate && members[sets.Find(pin)].size() != 1) continue;
      }
      join(a, b);
    }

  // Parts: the body holds every set that never moves; each other set is a part.
  plan.part_of.assign(n, -1);
  PlannedPart body;
  body.name = "body";
  body.is_body = true;
  body.motion = tracks.components.empty() ? MotionTrack() : tracks.components[0];
  for (auto& run : body.motion.poses)
    for (auto& p : run) p = Eigen::Isometry3d::Identity();
  plan.parts.push_back(body);
  std::vector<int> part_of_root(n, -1);
  for (int i = 0; i < n; ++i) {
    if (!printed[i]) continue;
    int r = sets.Find(i);
    if (part_of_root[r] < 0) {
      const MotionTrack& motion = tracks.components[defining[r] >= 0 ? defining[r] : r];
      bool still = true;
      for (int m : members[r]) still = still && tracks.components[m].is_identity();
      if (still) {
        part_of_root[r] = 0;
      } else {
        PlannedPart p;
        p.motion = motion;
        p.carrier = defining[r] >= 0 ? defining[r] : r;
        plan.parts.push_back(p);
        part_of_root[r] = static_cast<int>(plan.parts.size()) - 1;
      }
    }
    plan.part_of[i] = part_of_root[r];
    plan.parts[part_of_root[r]].components.push_back(i);
  }

  // A moving part of the shape goes with the parts of its handles.
  if (segmentation)
    for (size_t k = 0; k < segmentation->parts.size(); ++k) {
      const ShapePart& sp = segmentation->parts[k];
      int into = -1;
      for (int h : sp.handles) {
        int p = plan.part_of[h];
        if (p < 0) continue;
        if (into < 0) {
          into = p;
          continue;
        }
        if (p == into) continue;
        if (p == 0 || into == 0) {
          plan.notes.push_back("part '" + sp.name + "' is held by handles of the body and of a moving part; it moves with '" +
                               t.components[h].id + "'");
        }
        // Merge part p into `into`.
        int keep = std::min(p, into), drop = std::max(p, into);
        for (int c : plan.parts[drop].components) {
          plan.part_of[c] = keep;
          plan.parts[keep].components.push_back(c);
        }
        plan.parts[drop].components.clear();
        into = keep;
      }
      if (into < 0) continue;
      if (into == 0) {
        plan.notes.push_back("part '" + sp.name + "' is held by handles that never move: it is printed with the body");
        continue;
      }
      plan.parts[into].shape_part = static_cast<int>(k);
      plan.parts[into].motion = tracks.shape_parts[k];
      plan.parts[into].carrier = -1;
    }
  // Drop emptied parts and renumber.
  std::vector<PlannedPart> kept;
  std::vector<int> renumber(plan.parts.size(), -1);
  for (size_t p = 0; p < plan.parts.size(); ++p)
    if (p == 0 || !plan.parts[p].components.empty()) {
      renumber[p] = static_cast<int>(kept.size());
      kept.push_back(std::move(plan.parts[p]));
    }
  plan.parts = std::move(kept);
  for (int& p : plan.part_of)
    if (p >= 0) p = renumber[p];

  // Names.
  for (auto& p : plan.parts) {
    std::sort(p.components.begin(), p.components.end());
    if (p.is_body) continue;
    if (p.shape_part >= 0) {
      p.name = segmentation->parts[p.shape_part].name;
      continue;
    }
    int best = p.components.front();
    for (int c : p.components)
      if (KindInfo(t.components[c].kind).name_rank < KindInfo(t.components[best].kind).name_rank) best = c;
    p.name = t.components[best].id;
  }

  // Joints: where a part turns, slides or is pressed on a shaft of another part (or a bought
  // shaft), the part around it gets the shaft's bore.
  for (const auto& c : t.connections) {
    const ConnectionRule* rule = RuleOf(t, c);
    if (!rule || rule->shaft == ShaftSide::kNone) continue;
    const int shaft = rule->shaft == ShaftSide::kA ? c.a : c.b, mount = rule->shaft == ShaftSide::kA ? c.b : c.a;
    if (!printed[mount]) continue;
    int part = plan.part_of[mount];
    if (printed[shaft] && plan.part_of[shaft] == part) continue;
    const MotionTrack& shaft_motion = printed[shaft] ? plan.parts[plan.part_of[shaft]].motion : tracks.components[shaft];
    // Pressed when nothing moves between them at all (a turn about the shaft's axis is a bearing).
    Eigen::Vector3d off = d.axis(shaft).unitOrthogonal();
    std::vector<Eigen::Vector3d> around = {d.position(shaft), d.position(shaft) + off, d.position(shaft) + d.axis(shaft).cross(off)};
    bool rigid = c.type == ConnectionType::kFix && TrackDistance(shaft_motion, plan.parts[part].motion, around) < kSameMotion;
    JointCut j;
    j.shaft = shaft, j.part = part;
    j.clearance = rigid ? -options.press_fit_mm : d_gap;
    const std::string &sid = t.components[shaft].id, &mid = t.components[mount].id;
    if (!printed[shaft]) j.why = mid + " is pressed on " + solids[shaft].not_printed.substr(8);
    else if (rigid) j.why = mid + " is pressed on " + sid;
    else if (rule->joint == Joint::kRodThroughBoard) j.why = sid + " slides through " + mid;
    else j.why = mid + " turns on " + sid;
    plan.joints.push_back(j);
  }
  return plan;
}

}  // namespace cogform
