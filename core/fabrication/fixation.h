// Fixations (paper 7.3): what holds the mechanism's still parts, and the axles that turn in place,
// to the shell. A strut is a box from its anchor to the nearest inner wall that it can reach
// along an Embree ray without crossing any cutaway or other part (FABRICATION.md 5.6): the
// shortest such ray wins, downward ones a little preferred. A component that no strut can hold is a
// named failure, never a floating part.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "fabrication/fab_grid.h"
#include "fabrication/primitive.h"
#include "geometry/exact_shape.h"

namespace cogform {

struct Fixation {
  std::string owner;    // the component it holds
  std::string kind;     // "strut", "bearing", "holder", "wall" (held where it passes the shell)
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero(), direction = Eigen::Vector3d::Zero();
  double length = 0;    // mm from the anchor to the outer surface
  std::vector<Primitive> solids;  // what is printed (to be clipped to the shape)
};

// What a strut must keep out of: signed distances to the regions it may not cross (the cutaways
// of the part it belongs to, the other parts fused there), each with the component it belongs to.
struct Obstacle {
  std::string owner;
  std::function<double(const Eigen::Vector3d&)> distance;
  Box3 box;  // where the distance can be below the strut's reach (empty: everywhere)
};

struct StrutSearch {
  const ExactShape* shape = nullptr;  // the target's outer surface
  double shell_mm = 0;                // d_O
  double width_mm = 3;
  double max_length_mm = 40;
  double step_mm = 0.25;              // how densely a candidate is checked against the obstacles
  std::vector<Obstacle> obstacles;
  // Where a strut may end: for a moving part of the shape, only on its own surface.
  std::function<bool(const Eigen::Vector3d&)> may_end_at;
};

// The shortest valid strut from anchor along one of the directions, starting to check `start_mm`
// from the anchor (outside the owner itself); fails with a message naming the owner.
Result<Fixation> FindStrut(const StrutSearch& search, const std::string& owner, const Eigen::Vector3d& anchor,
                           const std::vector<Eigen::Vector3d>& directions, double start_mm);

// Candidate directions: 26 lattice directions and straight down, or (given an axis) 24 directions
// at right angles to it; both with the direction towards the closest point of the surface.
std::vector<Eigen::Vector3d> StrutDirections(const ExactShape& shape, const Eigen::Vector3d& anchor,
                                             const Eigen::Vector3d* perpendicular_to);

}  // namespace cogform
