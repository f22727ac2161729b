// Containment verified with Embree's exact signed distance on a dense sample set of each inside
// component: what the report, the GUI and the motion check say about "inside the shape".
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "geometry/target_shape.h"
#include "model/design.h"

namespace cogform {

struct ContainmentCheck {
  bool is_ok = true;
  double min_margin_mm = 1e300;  // over inside components: -(max sample distance) - (d_O + d_gap)
  std::string worst_component;
  std::vector<std::pair<std::string, double>> margins;  // per inside component
};

// only: the components to check (null: every inside component).
ContainmentCheck CheckContainment(const MechanismTemplate& t, const TargetShape& shape, const Design& design,
                                  const std::vector<int>* only = nullptr);

// Parts kept outside the shape (FORMAT.md "outside"), by the same exact distance: the margin of
// each is the least distance of its outer half's samples outside the surface, less d_gap.
ContainmentCheck CheckOutside(const MechanismTemplate& t, const TargetShape& shape, const Design& design);
bool HasOutsideParts(const MechanismTemplate& t);
// Inside parts and outside parts as one verdict: ok when both are, with the least margin of either.
ContainmentCheck CheckInsideAndOutside(const MechanismTemplate& t, const TargetShape& shape, const Design& design);

}  // namespace cogform
