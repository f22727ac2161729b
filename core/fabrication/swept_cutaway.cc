#include "fabrication/swept_cutaway.h"

#include <algorithm>
#include <cmath>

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
  double limit = 2 * tol;
  std::vector<SweepPose> kept;
  for (const auto& run : relative.poses) {
    plan.source_poses += run.size();
    if (run.empty()) continue;
    // The dense sequence: every simulated pose, with screw poses between those too far apart.
    std::vector<Eigen::Isometry3d> dense = {run[0]};
    std::vector<double> step_after;
    for (size_t s = 1; s < run.size(); ++s) {
      double step = Step(run[s - 1], run[s], shape);
      int pieces = std::max(1, static_cast<int>(std::ceil(step / limit)));
      pieces = std::min(pieces, 4096);
      for (int k = 1; k <= pieces; ++k) {
        dense.push_back(k == pieces ? run[s] : ScrewBetween(run[s - 1], run[s], double(k) / pieces));
        step_after.push_back(kNonScrewAllowance * step / pieces);
      }
    }
    // Thin: keep a pose when the path since the last kept one would pass the limit.
    std::vector<size_t> keep = {0};
    double path = 0;
    for (size_t i = 1; i < dense.size(); ++i) {
      if (path + step_after[i - 1] > limit) keep.push_back(i - 1), path = 0;
      path += step_after[i - 1];
    }
    if (keep.back() != dense.size() - 1) keep.push_back(dense.size() - 1);
    std::vector<double> span(keep.size(), 0);  // path from kept pose k to k + 1
    for (size_t k = 0; k + 1 < keep.size(); ++k)
      for (size_t i = keep[k]; i < keep[k + 1]; ++i) span[k] += step_after[i];
    for (size_t k = 0; k < keep.size(); ++k) {
      double before = k > 0 ? span[k - 1] : 0, after = k + 1 < keep.size() ? span[k] : 0;
      kept.push_back({dense[keep[k]], 0.5 * std::max(before, after)});
    }
  }
  // Poses that leave the shape where another already does (a still part, a round part turning
  // about its axis, the design pose of every run) are dropped.
  // Poses within a chord tolerance of one kept already are dropped, that one grown by the step
  // between them: a part that stands still, turns about its own round axis, or passes the same
  // place twice (a steering sweep goes 0, +25, -25, 0 degrees) needs it once.
  for (const auto& p : kept) {
    bool same = false;
    for (auto& q : plan.poses) {
      double step = Step(p.pose, q.pose, shape);
      if (step <= 0.5 * tol && step + std::max(q.grow, p.grow) <= tol + 1e-12) {
        q.grow = std::max(q.grow, std::max(p.grow, step));
        same = true;
        break;
      }
    }
    if (!same) plan.poses.push_back(p);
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
