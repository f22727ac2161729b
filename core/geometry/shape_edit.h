// Edits of the target shape (paper 6.2), applied to the placed mesh in cogform's frame (mm,
// +Z up, ground at z = 0): a non-uniform scale of the whole shape about the footprint centre on
// the ground, then slab stretches. Plain data, so a session can store, compare and undo it.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "geometry/axis_map.h"
#include "geometry/mesh.h"
#include "util/result.h"

namespace cogform {

// Everything beyond the cut plane (coordinate > cut_mm along axis) is stretched along the axis
// so that the shape's far side moves by amount_mm; the part before the cut is untouched. The map
// is linear beyond the cut, so no face folds over (amount_mm > -extent beyond the cut).
struct SlabStretch {
  int axis = 0;         // 0 x, 1 y, 2 z
  double cut_mm = 0;    // where the stretch starts
  double amount_mm = 0; // how far the far side moves (negative shortens)
  bool operator==(const SlabStretch& o) const {
    return axis == o.axis && cut_mm == o.cut_mm && amount_mm == o.amount_mm;
  }
};

struct ShapeEdit {
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();  // per axis, about (0, 0, 0)
  std::vector<SlabStretch> slabs;                   // applied in order, after the scale

  bool is_identity() const { return scale == Eigen::Vector3d::Ones() && slabs.empty(); }
  bool operator==(const ShapeEdit& o) const { return scale == o.scale && slabs == o.slabs; }
  bool operator!=(const ShapeEdit& o) const { return !(*this == o); }
};

// The edit as one map per axis (each coordinate of the edited shape depends on that coordinate
// alone), for a shape whose bounding box is `box`; an error names the edit that cannot be applied
// (a scale outside [0.1, 10], a cut outside the shape, a stretch that would fold the shape).
Result<std::array<AxisMap, 3>> ShapeEditMaps(const Box3& box, const ShapeEdit& edit);
// The edited copy of mesh, through ShapeEditMaps; an error as theirs.
Result<Mesh> ApplyShapeEdit(const Mesh& mesh, const ShapeEdit& edit);
Mesh MapMesh(const Mesh& mesh, const std::array<AxisMap, 3>& maps);

}  // namespace cogform
