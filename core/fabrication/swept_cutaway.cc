#include "fabrication/swept_cutaway.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace cogform {
namespace {

// Allowance for motion that is not a screw between two simulated poses (linkages).
constexpr double kNonScrewAllowance = 1.1;

double Step(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, const SweptShape& s) {
  if (s.axisymmetric) {
    // A round solid needs only its axis followed: the ends of its axis, and its radius tilting.
    Eigen::Vector3d e0 = s.centre - s.half_length * s.axis, e1 = s.centre + s.half_length * s.axis;
    double ends = std::max((b * e0 - a * e0).norm(), (b * e1 - a * e1).norm());
    Eigen::Vector3d a0 = a.linear() * s.axis, a1 = b.linear() * s.axis;
    double tilt = std::atan2(a0.cross(a1).norm(), a0.dot(a1));
    return ends + s.radius * std::abs(tilt);
  }
  return PoseStep(a, b, s.centre, s.radius);
}

}  // namespace

SweptShape ShapeOf(const std::vector<Primitive>& primitives) {
  SweptShape s;
  Box3 box;
  for (const auto& p : primitives) {
    Box3 b = p.Bounds();
    if (!b.empty()) box.Extend(b.min), box.Extend(b.max);
  }
  s.centre = box.empty() ? Eigen::Vector3d::Zero() : box.center();
  for (const auto& p : primitives)
    s.radius = std::max(s.radius, (p.pose.translation() - s.centre).norm() + p.BoundingRadius());
  if (primitives.size() == 1 && primitives[0].is_axisymmetric()) {
    const Primitive& p = primitives[0];
    s.axisymmetric = true;
    s.centre = p.pose.translation();
    s.axis = p.pose.linear().col(2);
    s.half_length = p.b + (p.kind == Primitive::Kind::kCapsule ? p.a : 0) + p.grow;
    s.radius = p.a + p.grow;
  }
  return s;
}

Eigen::Isometry3d ScrewBetween(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double f) {
  Eigen::Isometry3d delta = a.inverse() * b;
  Eigen::AngleAxisd aa(delta.linear());
  Eigen::Vector3d t = delta.translation();
  Eigen::Isometry3d part = Eigen::Isometry3d::Identity();
  if (std::abs(aa.angle()) < 1e-12) {
    part.translation() = f * t;
    return a * part;
  }
  Eigen::Vector3d u = aa.axis();
  Eigen::Vector3d along = t.dot(u) * u, across = t - along;
  // A point of the screw's axis: (I - R) c = across.
  double half = 0.5 * aa.angle();
  Eigen::Vector3d c = 0.5 * (across + u.cross(across) / std::tan(half));
  part.linear() = Eigen::AngleAxisd(f * aa.angle(), u).toRotationMatrix();
  part.translation() = c - part.linear() * c + f * along;
  return a * part;
}

SweepPlan PlanSweep(const MotionTrack& relative, const SweptShape& shape, double tol) {
  SweepPlan plan;
  // The dense path: every simulated pose, with screw poses between those too far apart, so that no
  // point moves more than a quarter of the tolerance from one to the next. reach is how far the
  // moving solid gets from a dense pose before the path is nearer the next one.
  struct Dense {
    Eigen::Isometry3d pose;
    double reach;
    Eigen::Vector3d centre;  // of the shape at this pose, for the spatial look-up below
  };
  const double spacing = 0.25 * tol;
  std::vector<Dense> dense;
  std::vector<size_t> run_end;  // one past each run's last dense pose
  for (const auto& run : relative.poses) {
    plan.source_poses += run.size();
    if (run.empty()) continue;
    dense.push_back({run[0], 0, run[0] * shape.centre});
    for (size_t s = 1; s < run.size(); ++s) {
      double step = Step(run[s - 1], run[s], shape);
      int pieces = std::min(4096, std::max(1, static_cast<int>(std::ceil(step / spacing))));
      double half = 0.5 * kNonScrewAllowance * step / pieces;
      for (int k = 1; k <= pieces; ++k) {
        dense.back().reach = std::max(dense.back().reach, half);
        Eigen::Isometry3d pose = k == pieces ? run[s] : ScrewBetween(run[s - 1], run[s], double(k) / pieces);
        dense.push_back({pose, half, pose * shape.centre});
      }
    }
    run_end.push_back(dense.size());
  }
  if (dense.empty()) return plan;

  // A cover of the path by balls of poses: a kept pose q stands for every dense pose d with
  // step(d, q) + reach(d) <= tol, and is grown by the largest of those. A part that stands still,
  // turns about its own round axis, or passes the same place again (a steering sweep goes 0, +25,
  // -25, 0 degrees; a drive goes round many times) is covered by the poses of its first pass.
  // Dense poses are found by their shape's centre, which moves no more than the step.
  std::unordered_map<uint64_t, std::vector<size_t>> cells;
  auto key = [&](const Eigen::Vector3i& c) {
    return (uint64_t(uint32_t(c.x())) * 73856093u) ^ (uint64_t(uint32_t(c.y())) * 19349663u) ^
           (uint64_t(uint32_t(c.z())) * 83492791u);
  };
  auto cell_of = [&](const Eigen::Vector3d& p) { return Eigen::Vector3i((p / tol).array().floor().cast<int>()); };
  for (size_t k = 0; k < dense.size(); ++k) cells[key(cell_of(dense[k].centre))].push_back(k);
  std::vector<char> covered(dense.size(), 0);
  auto coverable = [&](size_t d, size_t q) { return Step(dense[d].pose, dense[q].pose, shape) + dense[d].reach <= tol; };
  size_t run = 0;
  for (size_t i = 0; i < dense.size(); ++i) {
    while (i >= run_end[run]) ++run;
    if (covered[i]) continue;
    // The first pose not yet covered: its ball is centred as far down the path as still covers it.
    size_t q = i;
    while (q + 1 < run_end[run] && coverable(i, q + 1)) ++q;
    double grow = 0;
    Eigen::Vector3i c = cell_of(dense[q].centre);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = cells.find(key(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == cells.end()) continue;
          for (size_t d : it->second) {
            if (covered[d] && d != i) continue;
            double need = Step(dense[d].pose, dense[q].pose, shape) + dense[d].reach;
            if (need > tol) continue;
            covered[d] = 1;
            grow = std::max(grow, need);
          }
        }
    covered[i] = 1;
    grow = std::max(grow, Step(dense[i].pose, dense[q].pose, shape) + dense[i].reach);
    plan.poses.push_back({dense[q].pose, grow});
  }
  for (const auto& p : plan.poses) plan.max_grow = std::max(plan.max_grow, p.grow);
  return plan;
}

Result<FabGrid> SweepPrimitives(const std::vector<Primitive>& primitives, const SweepPlan& plan, double growth_mm,
                                double voxel_mm, const Progress& progress, const std::string& stage) {
  std::vector<Primitive> posed;
  posed.reserve(primitives.size() * plan.poses.size());
  for (const auto& pose : plan.poses)
    for (const auto& p : primitives) {
      Primitive q = p.Moved(pose.pose);
      q.grow += growth_mm + pose.grow;
      posed.push_back(q);
    }
  return FabGrid::FromPrimitives(posed, voxel_mm, progress, stage);
}

}  // namespace cogform
