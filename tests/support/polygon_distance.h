// The signed distance from a point to a simple polygon by brute force, every edge in turn and the
// sign by counting crossings (negative inside): what the rasters and prisms are checked against.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "fabrication/polygon2d.h"

namespace cogform::testing {

inline double BruteForcePolygonDistance(const Polygon2& p, const Eigen::Vector2d& q) {
  double best = 1e300;
  bool inside = false;
  for (size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector2d &a = p[i], &b = p[(i + 1) % p.size()];
    Eigen::Vector2d e = b - a;
    double t = std::clamp((q - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (q - a - t * e).norm());
    if ((a.y() > q.y()) != (b.y() > q.y()) && q.x() < a.x() + (q.y() - a.y()) * e.x() / e.y()) inside = !inside;
  }
  return inside ? -best : best;
}

}  // namespace cogform::testing
