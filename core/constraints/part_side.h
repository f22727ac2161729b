#pragma once
#include <vector>

#include "constraints/sample_hinge_cost.h"
#include "geometry/surface_samples.h"
#include "util/vec3.h"

namespace cogform {

// Containment per part of a segmented shape (paper 3.2), for parts cut by planes: every sample
// ball of a component stays on one side of one cutting plane, margin clear of it (a leg's handle
// inside its leg, a body part out of the leg).
//   r_i = sqrt(lambda) * max(rho_i + margin - n . (l_i - q), 0)     (mm)
// q, n: a point of the plane and its unit normal, pointing to the side the component keeps to.
// blocks: x (3), d (3), s (4)
struct PartSide {
  static constexpr int kNumBlocks = 3;
  static constexpr int kBlockSizes[kNumBlocks] = {3, 3, 4};
  static constexpr int kParameters = 10;

  ComponentKind kind;
  std::vector<SampleCoefficients> samples;
  double point[3], normal[3];
  double margin;
  double sqrt_weight;

  int num_residuals() const { return static_cast<int>(samples.size()); }

  template <typename T>
  T Residual(int i, T const* const* b) const {
    T p[3], rho;
    SampleWorld(kind, samples[i], b[0], b[1], b[2], p, &rho);
    T side = (p[0] - point[0]) * normal[0] + (p[1] - point[1]) * normal[1] + (p[2] - point[2]) * normal[2];
    T excess = rho + margin - side;
    return ScalarOf(excess) > 0 ? excess * sqrt_weight : T(0) * excess;
  }

  static ceres::CostFunction* Create(PartSide term) {
    return new SampleHingeCost<PartSide>(std::make_unique<PartSide>(std::move(term)));
  }
};

}  // namespace cogform
