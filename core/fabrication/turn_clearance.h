// The clearance of two parts of which one turns about a fixed axis relative to the other (a wheel in
// its arch, an axle in its bearing, a wheel on its axle), over every angle of the turn at once.
// About an axis (o, u) a point x has a profile P(x) = (distance from the axis, height along it);
// turning keeps profiles, and the distance from x to the circle of y is |P(x) - P(y)|. So the
// smallest distance between the two surfaces over every angle is the distance between their
// profiles, a question in the plane whatever the number of poses. P is 1-Lipschitz: a piece of a
// triangle of radius r round its centroid has its profile within r of the centroid's. Each surface
// is covered by profile points (pieces split to a size, one kept per small cell: the many
// triangles of a surface of revolution share one profile and cost one ring), nearest pairs of the
// two covers bound the distance from both sides, and the covers are refined, level by level, only
// where a nearer pair may still be.
// The motion check takes this for every pair whose poses are all turns about one axis
// (FABRICATION.md 5.9): it answers for the continuous turn, which holds at every sample too.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "geometry/mesh.h"

namespace cogform {

struct TurnAxis {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  // unit
};

// The axis every pose turns about (each a rotation about it, by any angle, or the identity),
// within tolerance_mm over a ball of radius reach_mm round centre; none when some pose slides
// along it, moves it, or tilts it, or when all are the identity.
std::optional<TurnAxis> CommonTurnAxis(const std::vector<Eigen::Isometry3d>& poses, const Eigen::Vector3d& centre,
                                       double reach_mm, double tolerance_mm);

struct TurnClearance {
  bool complete = false;      // false: more work than allowed was needed (nothing is known)
  bool within_reach = false;  // false: the surfaces never come within reach_mm of each other
  double lower_mm = 0;        // the smallest distance over every angle is at least this (-inf: below need) ...
  double upper_mm = 0;        // ... and at most this
  Eigen::Vector3d at = Eigen::Vector3d::Zero();  // the point of b nearest a's turning surface
  size_t samples = 0;         // profile points of the fine covers
};

// Distances beyond reach_mm are not resolved (reported as not within reach); once two points of the
// surfaces are found nearer than need_mm, the answer is that (lower -inf), and once the bound below
// reaches need_mm it stops there (need NaN: neither, always to the resolution). Otherwise lower is
// within resolution_mm of the truth. max_cells bounds the work (cells of the profile's covers). The
// surfaces only: whether one part is inside the other is for the caller to know at one pose (it
// cannot change while the surfaces stay apart).
TurnClearance ClearanceOverATurn(const Mesh& a, const Mesh& b, const TurnAxis& axis, double reach_mm, double need_mm,
                                 double resolution_mm, size_t max_cells);

}  // namespace cogform
