#include "constraints/parallel_axes.h"

#include <cmath>
#include <memory>

#include "support/gradient_check.h"

namespace cogform {
namespace {
using testing::GradientsAgree;
using testing::MaxAbs;
using testing::Residuals;

TEST(ParallelAxes, ZeroForParallelAndAntiparallel) {
  std::unique_ptr<ceres::CostFunction> f(ParallelAxes::Create());
  double a[3] = {0, 1, 0}, b[3] = {0, 1, 0}, c[3] = {0, -1, 0};
  EXPECT_LT(MaxAbs(Residuals(f.get(), {a, b})), 1e-15);
  EXPECT_LT(MaxAbs(Residuals(f.get(), {a, c})), 1e-15);
}

TEST(ParallelAxes, SineOfTheAngleOnAKnownViolation) {
  std::unique_ptr<ceres::CostFunction> f(ParallelAxes::Create());
  double a[3] = {0, 0, 1}, b[3] = {std::sin(0.3), 0, std::cos(0.3)};
  auto r = Residuals(f.get(), {a, b});
  EXPECT_NEAR(std::hypot(r[0], r[1]), std::sin(0.3), 1e-12);
}

TEST(ParallelAxes, GradientMatchesFiniteDifferences) {
  std::unique_ptr<ceres::CostFunction> f(ParallelAxes::Create());
  double a[3] = {0.1, 0.9, -0.2}, b[3] = {0.3, 0.8, 0.1};
  EXPECT_TRUE(GradientsAgree(f.get(), {a, b}));
}

}  // namespace
}  // namespace cogform
