// Cutaways of moving components (paper 7.2): the union of a component's exclusion region over its
// motion, in the frame of the part it cuts. Poses come from the forward simulation; between two of
// them the motion is taken as a screw, refined so that no point of the component moves more than a
// quarter of the chord tolerance from one pose to the next; the path is then covered by few kept
// poses, each grown by how far the solid gets from it along the stretch it stands for (at most the
// tolerance), so the sweep is never under-cut (FABRICATION.md 5.4) and a motion that passes the
// same place again costs nothing more.
#pragma once

#include <string>
#include <vector>

#include "fabrication/fab_grid.h"
#include "fabrication/motion_track.h"
#include "fabrication/primitive.h"

namespace cogform {

struct SweepPose {
  Eigen::Isometry3d pose;  // in the target part's frame, from the design pose
  double grow = 0;         // the chord bound added at this pose (mm)
};

struct SweepPlan {
  std::vector<SweepPose> poses;
  double max_grow = 0;     // the largest chord bound used (mm)
  size_t source_poses = 0; // poses of the simulation it came from
};

// Where a solid of bounding ball (centre, radius) and, when round about an axis, that axis
// (axisymmetric) must be posed to follow the relative motion.
struct SweptShape {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0;
  bool axisymmetric = false;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double half_length = 0;  // along the axis (axisymmetric solids)
};
SweptShape ShapeOf(const std::vector<Primitive>& primitives);

SweepPlan PlanSweep(const MotionTrack& relative, const SweptShape& shape, double chord_tolerance_mm);

// The screw motion a fraction f of the way from pose a to pose b.
Eigen::Isometry3d ScrewBetween(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double f);

// The union over the plan's poses of the primitives grown by growth_mm plus each pose's bound.
Result<FabGrid> SweepPrimitives(const std::vector<Primitive>& primitives, const SweepPlan& plan, double growth_mm,
                                double voxel_mm, const Progress& progress, const std::string& stage);

}  // namespace cogform
