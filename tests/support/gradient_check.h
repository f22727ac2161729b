// Compares a cost function's Jacobians with central finite differences (our own check, so the
// tolerance and the step can be stated per test).
#pragma once

#include <ceres/cost_function.h>

#include <cmath>
#include <string>
#include <vector>

namespace cogform::testing {

// Largest |J_autodiff - J_numeric| / max(1, |J|) over all entries; blocks point at the state.
inline double JacobianError(const ceres::CostFunction& cost, std::vector<double*> blocks, double step = 1e-6,
                            std::string* where = nullptr) {
  int m = cost.num_residuals();
  const auto& sizes = cost.parameter_block_sizes();
  std::vector<std::vector<double>> jac(sizes.size());
  std::vector<double*> jp;
  for (size_t b = 0; b < sizes.size(); ++b) {
    jac[b].assign(m * sizes[b], 0);
    jp.push_back(jac[b].data());
  }
  std::vector<double> r(m), rp(m), rm(m);
  cost.Evaluate(blocks.data(), r.data(), jp.data());
  double worst = 0;
  for (size_t b = 0; b < sizes.size(); ++b)
    for (int k = 0; k < sizes[b]; ++k) {
      double saved = blocks[b][k];
      blocks[b][k] = saved + step;
      cost.Evaluate(blocks.data(), rp.data(), nullptr);
      blocks[b][k] = saved - step;
      cost.Evaluate(blocks.data(), rm.data(), nullptr);
      blocks[b][k] = saved;
      for (int i = 0; i < m; ++i) {
        double numeric = (rp[i] - rm[i]) / (2 * step);
        double analytic = jac[b][i * sizes[b] + k];
        double err = std::abs(numeric - analytic) / std::max(1.0, std::abs(analytic));
        if (err > worst) {
          worst = err;
          if (where) *where = "block " + std::to_string(b) + " entry " + std::to_string(k) + " residual " + std::to_string(i);
        }
      }
    }
  return worst;
}

}  // namespace cogform::testing
