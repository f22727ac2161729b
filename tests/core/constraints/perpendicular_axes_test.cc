#include "constraints/perpendicular_axes.h"

#include <cmath>
#include <memory>

#include "support/gradient_check.h"

namespace cogform {
namespace {
using testing::GradientsAgree;
using testing::Residuals;

TEST(PerpendicularAxes, ZeroWhenPerpendicular) {
  std::unique_ptr<ceres::CostFunction> f(PerpendicularAxes::Create());
  double a[3] = {0, 1, 0}, b[3] = {0, 0, 1};
  EXPECT_NEAR(Residuals(f.get(), {a, b})[0], 0, 1e-15);
}

TEST(PerpendicularAxes, CosineOnAKnownViolation) {
  std::unique_ptr<ceres::CostFunction> f(PerpendicularAxes::Create());
  double a[3] = {0, 0, 1}, b[3] = {std::sin(1.0), 0, std::cos(1.0)};
  EXPECT_NEAR(Residuals(f.get(), {a, b})[0], std::cos(1.0), 1e-14);
}

TEST(PerpendicularAxes, GradientMatchesFiniteDifferences) {
  std::unique_ptr<ceres::CostFunction> f(PerpendicularAxes::Create());
  double a[3] = {0.1, 0.9, -0.2}, b[3] = {0.3, 0.2, 0.9};
  EXPECT_TRUE(GradientsAgree(f.get(), {a, b}));
}

}  // namespace
}  // namespace cogform
