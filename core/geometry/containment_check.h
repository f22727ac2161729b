// Containment verified with Embree's exact signed distance on a dense sample set of each inside
// component: what the report, the GUI and the motion check say about "inside the shape".
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "geometry/surface_samples.h"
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

// The worst clearance from the shell of some inside parts over a motion's poses, as
// CheckContainment measures each pose, with far fewer of Embree's exact distances: the signed
// distance changes by no more than a point moves (it is 1-Lipschitz), so a sample whose last
// exact distance plus how far it has moved since cannot beat the worst found so far is not asked
// again. The worst margin, its pose and its part are the ones checking every pose gives.
class ContainmentOverMotion {
 public:
  ContainmentOverMotion(const MechanismTemplate& t, const TargetShape& shape, const Design& design,
                        std::vector<int> parts);
  // The parts at one more pose; true when it is the worst so far (strictly: ties keep the first).
  bool Check(const Design& posed);
  double min_margin_mm() const { return -worst_ - need_; }
  const std::string& worst_component() const { return worst_component_; }
  int exact_queries() const { return exact_queries_; }  // Embree's distances asked so far

 private:
  struct Tracked {
    int part;
    SampleCoefficients coefficients;
    Eigen::Vector3d last_point;  // where the exact distance was last taken
    double last_distance;        // that distance, mm (+inf: never yet)
  };
  const MechanismTemplate& t_;
  const TargetShape& shape_;
  double need_;
  std::vector<Tracked> tracked_;
  double worst_ = -1e300;  // the largest signed distance plus ball radius so far
  std::string worst_component_;
  int exact_queries_ = 0;
};

// Parts kept outside the shape (FORMAT.md "outside"), by the same exact distance: the margin of
// each is the least distance of its outer half's samples outside the surface, less d_gap.
ContainmentCheck CheckOutside(const MechanismTemplate& t, const TargetShape& shape, const Design& design);
bool HasOutsideParts(const MechanismTemplate& t);
// Inside parts and outside parts as one verdict: ok when both are, with the least margin of either.
ContainmentCheck CheckInsideAndOutside(const MechanismTemplate& t, const TargetShape& shape, const Design& design);

}  // namespace cogform
