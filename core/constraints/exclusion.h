#pragma once
#include <vector>

#include "constraints/component_samples.h"
#include "constraints/sample_hinge_cost.h"
#include "geometry/sdf_grid.h"

namespace cogform {

// Exclusion of a part that must stay outside the target shape (a propeller above the body), the
// mirror of Containment:
//   r_i = sqrt(lambda) * max(clearance + rho_i - d(l_i, S), 0)     (mm)
// over the samples of its outer half (OutsideSamples): the inner half, where it is attached to
// what carries it, may enter the shape, except on a face nothing is attached to (FreeFace).
// clearance: d_gap plus the containment safety.
// blocks: x (3), d (3), s (4)
struct Exclusion : ComponentSamples {
  const SdfGrid* grid;
  double clearance;
  double sqrt_weight;

  template <typename T>
  T Residual(int i, T const* const* b) const {
    T p[3], rho;
    World(i, b, p, &rho);
    return WeightedExcess(T(clearance) + rho - grid->Distance(p), sqrt_weight);
  }

  static ceres::CostFunction* Create(Exclusion term) {
    return new SampleHingeCost<Exclusion>(std::make_unique<Exclusion>(std::move(term)));
  }
};

}  // namespace cogform
