#pragma once
#include <vector>

#include "constraints/component_samples.h"
#include "constraints/sample_hinge_cost.h"
#include "geometry/sdf_grid.h"

namespace cogform {

// Containment (paper Eq. 4 and 6) of one component that must lie inside the target shape:
//   r_i = sqrt(lambda) * max(d(l_i, S) + rho_i + d_O + d_gap + margin, 0)     (mm)
// d: the shape's signed distance (trilinear in the grid, exact gradient of the interpolant),
// l_i, rho_i: sample centres and ball radii. One hinge per sample instead of the max over samples:
// the energy is zero exactly when the max term is, and every offending sample gets a gradient.
// margin: a small safety so that the exact (Embree) check passes where the grid says 0.
// blocks: x (3), d (3), s (4)
struct Containment : ComponentSamples {
  const SdfGrid* grid;
  double clearance;  // d_O + d_gap + margin, mm
  double sqrt_weight;

  template <typename T>
  T Residual(int i, T const* const* b) const {
    T p[3], rho;
    World(i, b, p, &rho);
    return WeightedExcess(grid->Distance(p) + rho + clearance, sqrt_weight);
  }

  static ceres::CostFunction* Create(Containment term) {
    return new SampleHingeCost<Containment>(std::make_unique<Containment>(std::move(term)));
  }
};

}  // namespace cogform
