// Exact queries on the target mesh through Embree: closest point, inside/outside and signed
// distance. Used to verify what the solver found (the report's containment figures), for
// picking, and as a fallback while a new distance grid is being built.
#pragma once

#include <limits>
#include <memory>

#include "geometry/mesh.h"
#include "util/result.h"

namespace cogform {

class ExactShape {
 public:
  // How Embree builds its tree: for fast queries (the default), or for a fast build (a quarter
  // of the time on car_sports' 97k triangles, for a shape edit's first answer, with queries about
  // a fifth slower; they are exact either way).
  enum class Tree { kForQueries, kForBuildSpeed };
  static Result<std::unique_ptr<ExactShape>> Build(const Mesh& mesh, Tree tree = Tree::kForQueries);
  ~ExactShape();
  ExactShape(const ExactShape&) = delete;
  ExactShape& operator=(const ExactShape&) = delete;

  // Closest point on the surface, its unsigned distance (mm) and the index of its triangle.
  // within: a guess of an upper bound on the distance (mm). Embree then looks only at triangles
  // that near, far fewer than from an unbounded start; when none is that near, the search runs
  // again unbounded, so the answer is exact whatever the guess.
  Eigen::Vector3d ClosestPoint(const Eigen::Vector3d& p, double* distance = nullptr, int* face = nullptr,
                               double within = std::numeric_limits<double>::infinity()) const;
  // Parity of ray crossings, voted over five directions: a single ray through a vertex or an
  // edge counts every triangle there, so one vote alone is unreliable.
  bool IsInside(const Eigen::Vector3d& p) const;
  // Negative inside, mm; within as for ClosestPoint.
  double SignedDistance(const Eigen::Vector3d& p, double within = std::numeric_limits<double>::infinity()) const;
  // First hit along a ray beyond t_near (mm); returns false when nothing is hit.
  bool Raycast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double* t, double t_near = 0) const;

 private:
  ExactShape() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3d ClosestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c);

}  // namespace cogform
