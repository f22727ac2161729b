#pragma once
#include <ceres/autodiff_cost_function.h>

#include <vector>

#include "geometry/sdf_grid.h"
#include "geometry/surface_samples.h"

namespace cogform {

// Containment (paper Eq. 4 and 6) of one component that must lie inside the target shape:
//   r_i = sqrt(lambda) * max(d(l_i, S) + rho_i + d_O + d_gap + margin, 0)     (mm)
// d: the shape's signed distance (trilinear in the grid, exact gradient of the interpolant),
// l_i, rho_i: sample centres and ball radii. One hinge per sample instead of the max over samples:
// the energy is zero exactly when the max term is, and every offending sample gets a gradient.
// margin: a small safety so that the exact (Embree) check passes where the grid says 0.
// blocks: x (3), d (3), s (4)
struct Containment {
  const SdfGrid* grid;
  ComponentKind kind;
  std::vector<SampleCoefficients> samples;
  double clearance;  // d_O + d_gap + margin, mm
  double sqrt_weight;

  template <typename T>
  bool operator()(const T* x, const T* d, const T* s, T* r) const {
    T p[3], rho;
    for (size_t i = 0; i < samples.size(); ++i) {
      SampleWorld(kind, samples[i], x, d, s, p, &rho);
      T excess = grid->Distance(p) + rho + clearance;
      r[i] = ScalarOf(excess) > 0 ? excess * sqrt_weight : T(0) * excess;
    }
    return true;
  }

  static ceres::CostFunction* Create(Containment term) {
    auto* f = new Containment(std::move(term));
    return new ceres::AutoDiffCostFunction<Containment, ceres::DYNAMIC, 3, 3, 4>(
        f, static_cast<int>(f->samples.size()));
  }
};

}  // namespace cogform
