#pragma once
#include <vector>

#include "constraints/component_samples.h"
#include "constraints/sample_hinge_cost.h"

namespace cogform {

// Containment per part of a segmented shape (paper 3.2), for parts with planes: every sample
// ball of a component stays on one side of one cutting plane, margin clear of it (a leg's handle
// inside its leg, a body part out of the leg).
//   r_i = sqrt(lambda) * max(rho_i + margin - n . (l_i - q), 0)     (mm)
// q, n: a point of the plane and its unit normal, pointing to the side the component keeps to.
// blocks: x (3), d (3), s (4)
struct PartSide : ComponentSamples {
  double point[3], normal[3];
  double margin;
  double sqrt_weight;

  template <typename T>
  T Residual(int i, T const* const* b) const {
    T p[3], rho;
    World(i, b, p, &rho);
    T side = (p[0] - point[0]) * normal[0] + (p[1] - point[1]) * normal[1] + (p[2] - point[2]) * normal[2];
    return WeightedExcess(rho + margin - side, sqrt_weight);
  }

  static ceres::CostFunction* Create(PartSide term) {
    return new SampleHingeCost<PartSide>(std::make_unique<PartSide>(std::move(term)));
  }
};

}  // namespace cogform
