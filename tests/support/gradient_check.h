// ceres::GradientChecker on one cost function at one state, with the tolerance stated per test.
#pragma once

#include <ceres/gradient_checker.h>
#include <gtest/gtest.h>

#include <vector>

namespace cogform::testing {

// True when the Jacobians agree with central finite differences within relative_precision.
inline ::testing::AssertionResult GradientsAgree(const ceres::CostFunction* cost, std::vector<double*> blocks,
                                                 double relative_precision = 1e-6) {
  ceres::NumericDiffOptions options;
  // GradientChecker extrapolates with Ridders' method, whose first step is 1% of the value by
  // default: that crosses the kink of a hinge 1 mm away. Start well inside the smooth piece.
  options.ridders_relative_initial_step_size = 1e-5;
  const std::vector<const ceres::Manifold*>* no_manifolds = nullptr;
  ceres::GradientChecker checker(cost, no_manifolds, options);
  ceres::GradientChecker::ProbeResults results;
  if (checker.Probe(blocks.data(), relative_precision, &results)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << results.error_log;
}

// Residuals of a cost function at a state.
inline std::vector<double> Residuals(const ceres::CostFunction* cost, std::vector<double*> blocks) {
  std::vector<double> r(cost->num_residuals());
  cost->Evaluate(blocks.data(), r.data(), nullptr);
  return r;
}

inline double MaxAbs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

}  // namespace cogform::testing
