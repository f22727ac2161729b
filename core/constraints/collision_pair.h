#pragma once
#include <ceres/autodiff_cost_function.h>

#include <vector>

#include "geometry/proxy_sdf.h"
#include "geometry/surface_samples.h"

namespace cogform {

// COLLISION, the default between unconnected parts: every sample ball of a stays d_gap clear of
// b's proxy and every sample ball of b of a's proxy (paper 5.2.2).
//   r_i = min(dist_b(l_i) - rho_i - d_gap, 0)   l, rho: sample centre and ball radius (mm)
// blocks: x_a (3), d_a (3), s_a (4), x_b (3), d_b (3), s_b (4); one residual per sample.
struct CollisionPair {
  ComponentKind kind_a, kind_b;
  std::vector<SampleCoefficients> samples_a, samples_b;
  double gap;

  template <typename T>
  bool operator()(const T* xa, const T* da, const T* sa, const T* xb, const T* db, const T* sb,
                  T* r) const {
    size_t n = 0;
    T p[3], rho;
    for (const auto& c : samples_a) {
      SampleWorld(kind_a, c, xa, da, sa, p, &rho);
      r[n++] = Hinge(ProxyDistance(kind_b, p, xb, db, sb) - rho - gap);
    }
    for (const auto& c : samples_b) {
      SampleWorld(kind_b, c, xb, db, sb, p, &rho);
      r[n++] = Hinge(ProxyDistance(kind_a, p, xa, da, sa) - rho - gap);
    }
    return true;
  }
  int num_residuals() const { return static_cast<int>(samples_a.size() + samples_b.size()); }

  static ceres::CostFunction* Create(CollisionPair pair) {
    auto* f = new CollisionPair(std::move(pair));
    return new ceres::AutoDiffCostFunction<CollisionPair, ceres::DYNAMIC, 3, 3, 4, 3, 3, 4>(
        f, f->num_residuals());
  }
};

}  // namespace cogform
