#pragma once
#include <ceres/sized_cost_function.h>

namespace cogform {

// A weak pull of one parameter block towards where the projection started. It turns the
// projection into (nearly) the closest point on the manifold: without it, directions the
// constraints do not see are free, and the solver wandered along them. The weight is so small
// that the hard residuals it leaves are about weight^2 * (distance moved), below the tolerance.
//   r = w (p - p_start)     block p (N), units of p
template <int N>
class ProximalAnchor : public ceres::SizedCostFunction<N, N> {
 public:
  ProximalAnchor(const double* start, double weight) : start_(start), weight_(weight) {}
  bool Evaluate(double const* const* p, double* r, double** jacobians) const override {
    for (int i = 0; i < N; ++i) r[i] = weight_ * (p[0][i] - start_[i]);
    if (jacobians && jacobians[0])
      for (int i = 0; i < N * N; ++i) jacobians[0][i] = (i % (N + 1) == 0) ? weight_ : 0.0;
    return true;
  }

 private:
  const double* start_;  // owned by the solver, updated before each projection
  double weight_;
};

}  // namespace cogform
