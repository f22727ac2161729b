// Where a whole mechanism goes in a shape before the local solve: a turn about the vertical, a
// uniform scale and a shift (issue 12's automatic fit searches over these).
#pragma once

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "geometry/mesh.h"
#include "model/design.h"

namespace cogform {

struct Placement {
  double yaw_deg = 0;                                 // about the vertical through the pivot
  double scale = 1;                                   // every length, about the pivot
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();    // mm, after turning and scaling
  // mm: everything rises this much and whatever rests on the ground plane (a wheel) grows by as
  // much to keep touching it; a body high above the ground is reached with the rest unscaled.
  double lift_mm = 0;
  std::string Describe() const;  // "yaw 180, scale 1.45, lift 20 mm, shift (+12, 0, 0) mm"
};

// Scalars that are lengths (mm) and so follow the scale; teeth follow it too when the module is
// fixed (a gear whose module is free keeps its teeth and scales its module).
bool IsScaledScalar(const char* name);

// The design moved by a placement about pivot. Lengths (radii, lengths, thicknesses, widths) and
// teeth scale together, so a gear keeps its module and meshing gears stay meshed; each scalar is
// then brought within its bounds (the projection that follows repairs what that breaks). A ground
// plane does not move: with the pivot on it, what rests on the ground stays there.
Design PlaceDesign(const MechanismTemplate& t, const Design& d, const Eigen::Vector3d& pivot, const Placement& p);

// The pivot placements turn and scale about: on the ground below the centre of the mechanism's
// box when it has a ground plane, else the centre of its box (ground plane excluded).
Eigen::Vector3d PlacementPivot(const MechanismTemplate& t, const Design& d);

// The scales a template's `proportional` groups allow (each member's bounds over its template
// value, intersected); [0, inf] when it has none.
std::pair<double, double> ProportionalScaleRange(const MechanismTemplate& t);

// The placements worth screening for design d in a shape of the given box: turns of 0 and 180
// degrees (and 90 and 270 when the shape's footprint is nearly square), scales from 0.6 to 3.2 that
// keep the mechanism's inside parts no larger than the shape and its proportional groups within
// their range, shifts over the shape's box
// (horizontal only for a grounded mechanism, which stays on the ground) and, for a grounded one,
// lifts up to 40 % of the shape's height.
std::vector<Placement> CandidatePlacements(const MechanismTemplate& t, const Design& d, const Box3& shape_box);

}  // namespace cogform
