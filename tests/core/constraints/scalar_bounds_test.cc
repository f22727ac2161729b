// ScalarAtLeast and ScalarWithinBounds: the unary validity hinges.
#include <memory>

#include "constraints/scalar_at_least.h"
#include "constraints/scalar_within_bounds.h"
#include "support/gradient_check.h"

namespace cogform {
namespace {
using testing::GradientsAgree;
using testing::Residuals;

TEST(ScalarAtLeast, ZeroAboveTheMinimum) {
  double s[4] = {12, 0, 0, 0};
  std::unique_ptr<ceres::CostFunction> f(ScalarAtLeast::Create(0, 10));
  EXPECT_EQ(Residuals(f.get(), {s})[0], 0);
}

TEST(ScalarAtLeast, ShortfallBelowTheMinimum) {
  double s[4] = {0, 0, 8.5, 0};
  std::unique_ptr<ceres::CostFunction> f(ScalarAtLeast::Create(2, 10));
  EXPECT_NEAR(Residuals(f.get(), {s})[0], -1.5, 1e-15);
}

TEST(ScalarAtLeast, GradientMatchesFiniteDifferencesOnBothSides) {
  double below[4] = {0, 0, 8.5, 0}, above[4] = {0, 0, 11, 0};
  std::unique_ptr<ceres::CostFunction> f(ScalarAtLeast::Create(2, 10));
  EXPECT_TRUE(GradientsAgree(f.get(), {below}));
  EXPECT_TRUE(GradientsAgree(f.get(), {above}));
}

TEST(ScalarWithinBounds, ZeroInsideAndShortfallOutside) {
  std::unique_ptr<ceres::CostFunction> f(ScalarWithinBounds::Create(1, 30, 150));
  double inside[4] = {0, 80, 0, 0}, low[4] = {0, 25, 0, 0}, high[4] = {0, 151, 0, 0};
  EXPECT_EQ(testing::MaxAbs(Residuals(f.get(), {inside})), 0);
  EXPECT_NEAR(Residuals(f.get(), {low})[0], -5, 1e-15);
  EXPECT_NEAR(Residuals(f.get(), {high})[1], -1, 1e-15);
  EXPECT_TRUE(GradientsAgree(f.get(), {low}));
  EXPECT_TRUE(GradientsAgree(f.get(), {high}));
}

}  // namespace
}  // namespace cogform
