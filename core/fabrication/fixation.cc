#include "fabrication/fixation.h"

#include <algorithm>
#include <cmath>

namespace cogform {

std::vector<Eigen::Vector3d> StrutDirections(const ExactShape& shape, const Eigen::Vector3d& anchor,
                                             const Eigen::Vector3d* axis) {
  std::vector<Eigen::Vector3d> dirs;
  Eigen::Vector3d closest = shape.ClosestPoint(anchor) - anchor;
  if (axis) {
    Eigen::Vector3d a = axis->normalized(), u = a.unitOrthogonal(), v = a.cross(u);
    for (int k = 0; k < 24; ++k) {
      double t = 2 * M_PI * k / 24;
      dirs.push_back(std::cos(t) * u + std::sin(t) * v);
    }
    for (Eigen::Vector3d w : {closest, Eigen::Vector3d(-Eigen::Vector3d::UnitZ())}) {
      w -= w.dot(a) * a;
      if (w.norm() > 1e-9) dirs.push_back(w.normalized());
    }
    return dirs;
  }
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z)
        if (x || y || z) dirs.push_back(Eigen::Vector3d(x, y, z).normalized());
  if (closest.norm() > 1e-9) dirs.push_back(closest.normalized());
  return dirs;
}

Result<Fixation> FindStrut(const StrutSearch& s, const std::string& owner, const Eigen::Vector3d& anchor,
                           const std::vector<Eigen::Vector3d>& directions, double start_mm) {
  double best_score = 1e300;
  Fixation best;
  int blocked = 0, too_long = 0, no_wall = 0;
  double half = 0.5 * s.width_mm;
  for (const auto& dir : directions) {
    Eigen::Vector3d u = dir.normalized();
    double hit;
    if (!s.shape->Raycast(anchor, u, &hit, 0)) {
      ++no_wall;
      continue;
    }
    if (hit > s.max_length_mm + s.shell_mm || hit <= start_mm) {
      ++too_long;
      continue;
    }
    if (s.may_end_at && !s.may_end_at(anchor + hit * u)) {
      ++no_wall;
      continue;
    }
    // The strut's section: its centre line, its corners and the middles of its sides.
    Eigen::Vector3d a = u.unitOrthogonal(), b = u.cross(a);
    std::vector<Eigen::Vector3d> section = {Eigen::Vector3d::Zero()};
    for (int k = 0; k < 8; ++k) {
      double t = M_PI * k / 4;
      double r = (k % 2) ? half * std::sqrt(2.0) : half;
      section.push_back(r * (std::cos(t) * a + std::sin(t) * b));
    }
    bool clear = true;
    // Up to the inner wall: within the shell the strut is part of it anyway.
    double end = std::max(start_mm, hit - s.shell_mm);
    for (double t = start_mm; t <= end + 1e-9 && clear; t += s.step_mm)
      for (const auto& off : section) {
        Eigen::Vector3d p = anchor + t * u + off;
        for (const auto& o : s.obstacles) {
          if (o.owner == owner) continue;
          if (!o.box.empty() && ((p.array() < o.box.min.array()).any() || (p.array() > o.box.max.array()).any())) continue;
          if (o.distance(p) < 0.5 * s.step_mm) {
            clear = false;
            break;
          }
        }
        if (!clear) break;
      }
    if (!clear) {
      ++blocked;
      continue;
    }
    double score = hit * (1 - 0.15 * std::max(0.0, -u.z()));
    if (score < best_score) {
      best_score = score;
      best.owner = owner;
      best.kind = "strut";
      best.anchor = anchor;
      best.direction = u;
      best.length = hit;
    }
  }
  if (best_score == 1e300)
    return MakeError("no strut can hold '" + owner + "': of " + std::to_string(directions.size()) + " directions, " +
                     std::to_string(blocked) + " cross a cutaway or another part, " + std::to_string(too_long) +
                     " reach no wall within " + std::to_string(static_cast<int>(s.max_length_mm)) + " mm and " +
                     std::to_string(no_wall) + " end outside the part; move it nearer a wall, or allow longer struts");
  // The box runs from the anchor to just past the outer surface; the assembly clips it to the shape.
  double length = best.length + 0.5 * s.shell_mm;
  Eigen::Matrix3d axes;
  axes.col(0) = best.direction;
  axes.col(1) = best.direction.unitOrthogonal();
  axes.col(2) = axes.col(0).cross(axes.col(1));
  best.solids.push_back(Primitive::Box(anchor + 0.5 * length * best.direction, axes,
                                       Eigen::Vector3d(0.5 * length, half, half)));
  return best;
}

}  // namespace cogform
