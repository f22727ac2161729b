#include "constraints/bar_on_pin.h"

#include <cmath>
#include <memory>

#include "support/gradient_check.h"

namespace cogform {
namespace {
using testing::GradientsAgree;
using testing::MaxAbs;
using testing::Residuals;

TEST(BarOnPin, ZeroWithTheBarsEndOnThePinWithinItsLength) {
  // A 30 mm bar along x centred at (25, 4, 10): its end+ is at (40, 4, 10), on a pin along y
  // centred at (40, 2, 10), 8 mm long.
  double xp[3] = {40, 2, 10}, dp[3] = {0, 1, 0}, sp[4] = {1, 8, 0, 0};
  double xb[3] = {25, 4, 10}, db[3] = {1, 0, 0}, sb[4] = {30, 3, 0, 0};
  std::unique_ptr<ceres::CostFunction> f(BarOnPin::Create(1, 0));
  EXPECT_LT(MaxAbs(Residuals(f.get(), {xp, dp, sp, xb, db, sb})), 1e-14);
}

TEST(BarOnPin, KnownViolations) {
  double xp[3] = {40, 2, 10}, dp[3] = {0, 1, 0}, sp[4] = {1, 8, 0, 0};
  // end- of the bar: (10, 9, 12.5): 2.5 mm off the pin's line in z (and 30 in x), 7 mm along
  // it (3 beyond its half length), and the bar tilted 0.6 out of the pin's plane.
  double xb[3] = {22, 1.8, 12.5}, db[3] = {0.8, -0.6, 0}, sb[4] = {30, 3, 0, 0};
  std::unique_ptr<ceres::CostFunction> f(BarOnPin::Create(-1, 0));
  auto r = Residuals(f.get(), {xp, dp, sp, xb, db, sb});
  double e[3] = {22 - 12, 1.8 + 9, 12.5};  // end- = x - 15 d
  EXPECT_NEAR(std::hypot(r[0], r[1]), std::hypot(e[0] - 40, e[2] - 10), 1e-12);
  EXPECT_NEAR(r[2], -0.6, 1e-14);
  EXPECT_NEAR(r[3], 4 - std::abs(e[1] - 2), 1e-12);  // 4.8 mm beyond the pin's end
}

TEST(BarOnPin, GradientMatchesFiniteDifferences) {
  double xp[3] = {40.2, 2.1, 10.3}, dp[3] = {0.05, 0.99, 0.1}, sp[4] = {1, 8, 0, 0};
  double xb[3] = {25.5, 7.9, 10.2}, db[3] = {0.99, 0.1, 0.05}, sb[4] = {30, 3, 0, 0};  // end 6 mm along: hinge active
  std::unique_ptr<ceres::CostFunction> f(BarOnPin::Create(1, 0));
  EXPECT_TRUE(GradientsAgree(f.get(), {xp, dp, sp, xb, db, sb}));
}

}  // namespace
}  // namespace cogform
