// The target shape prepared for retargeting: read, checked, normalised (unit, up axis, lowest
// point on the ground, footprint centred at the origin), with its distance grid and exact
// queries.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "geometry/exact_shape.h"
#include "geometry/mesh_check.h"
#include "geometry/sdf_grid.h"
#include "geometry/up_axis.h"
#include "util/result.h"

namespace cogform {

struct ShapeOptions {
  double size_mm = 0;    // > 0: scale uniformly so the longest bounding-box side is this long
  char up = 'z';         // the file's up axis: 'x', 'y' or 'z'; cogform's +Z is up; 'a': chosen (below)
  double yaw_deg = std::numeric_limits<double>::quiet_NaN();  // NaN: align lengths automatically
  SdfGridOptions grid;
};

struct TargetShape {
  std::string source;
  Mesh mesh;  // normalised, mm
  MeshCheck check;
  std::string repairs;  // what was repaired on load, empty when nothing
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // file -> cogform frame
  char up = 'z';         // the file's axis that was put up (the chosen one for 'a')
  std::string up_why;    // for 'a': why that axis, in plain words
  std::vector<char> up_ranking;  // for 'a': the three axes, most room first
  double scale = 1;
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  std::unique_ptr<SdfGrid> grid;
  std::unique_ptr<ExactShape> exact;
};

// Embree's exact signed distance at p (mm, negative inside), its closest-point search bounded by
// the grid's distance there plus two voxels: the answer is exact whatever the grid says (a bound
// too small costs a second, unbounded search), and a point deep inside visits a few triangles
// instead of hundreds.
double ExactSignedDistance(const TargetShape& shape, const Eigen::Vector3d& p);

// extent: the mechanism's box (x, y along the ground, z up). Its footprint picks the yaw that
// aligns the shape's long side with the mechanism's (unless options.yaw_deg is set); with up 'a'
// the whole box picks the up axis: the one of x, y, z that lets the mechanism's box grow largest
// inside the shape's box (long side along long side), ties going to z, then y.
Result<std::unique_ptr<TargetShape>> PrepareTargetShape(const Mesh& mesh, const std::string& source,
                                                        const ShapeOptions& options,
                                                        const Eigen::Vector3d& extent);
// The same placed shape edited by maps (ShapeEditMaps of the loaded shape), at once: the edited
// mesh and its exact queries (on a tree built for speed), and loaded_grid (the loaded shape's field) warped by the maps,
// SdfGrid::Warped: a field that never claims more room than there is, until the edited mesh's
// own is built (SdfGrid::Build, which takes seconds: the session runs it on a thread).
Result<std::unique_ptr<TargetShape>> WarpTarget(const TargetShape& placed, Mesh edited, const SdfGrid& loaded_grid,
                                               const std::array<AxisMap, 3>& maps);

}  // namespace cogform
