// Containment per part of a segmented shape: a component that belongs to a part (a handle and
// what the segmentation lists with it) must lie inside the shape within that part; every other
// inside component must lie within the body. Checked with Embree on the dense sample set.
#pragma once

#include <string>
#include <vector>

#include "geometry/shape_segmentation.h"
#include "geometry/target_shape.h"
#include "model/design.h"

namespace cogform {

struct PartContainment {
  std::string component, part;  // the part it belongs to
  int samples = 0, outside_shape = 0, in_other_part = 0;
  std::string other_part;       // where a misplaced sample lies (the first one found)
  bool is_ok() const { return outside_shape == 0 && in_other_part == 0; }
};

struct PartContainmentCheck {
  bool is_ok = true;
  std::vector<PartContainment> components;  // every component checked
  std::string message;                      // plain words for the first failure, empty when ok
};

PartContainmentCheck CheckPartContainment(const MechanismTemplate& t, const TargetShape& shape,
                                          const ShapeSegmentation& segmentation, const Design& design);

}  // namespace cogform
