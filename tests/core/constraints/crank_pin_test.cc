#include "constraints/crank_pin.h"

#include <cmath>
#include <memory>

#include "support/gradient_check.h"

namespace cogform {
namespace {
using testing::GradientsAgree;
using testing::MaxAbs;
using testing::Residuals;

// A disk on +y: its frame is u = -z, v = -x, so phase -90 degrees points the crank at +x.
TEST(CrankPin, ZeroWithThePinAtTheCrankRadiusAndPhase) {
  double xd[3] = {0, 0, 30}, dd[3] = {0, 1, 0}, sd[4] = {14, 3, 10, -M_PI / 2};
  double xp[3] = {10, 0, 30}, dp[3] = {0, 1, 0};
  std::unique_ptr<ceres::CostFunction> f(CrankPin::Create());
  EXPECT_LT(MaxAbs(Residuals(f.get(), {xd, dd, sd, xp, dp})), 1e-14);
  sd[3] = 0;  // phase 0: the crank points along u = -z
  double below[3] = {0, 0, 20};
  EXPECT_LT(MaxAbs(Residuals(f.get(), {xd, dd, sd, below, dp})), 1e-14);
}

TEST(CrankPin, KnownViolations) {
  double xd[3] = {0, 0, 30}, dd[3] = {0, 1, 0}, sd[4] = {14, 3, 10, -M_PI / 2};
  double xp[3] = {12, 1, 30}, dp[3] = {0.6, 0.8, 0};  // 2 mm too far out, 1 mm off the plane, tilted
  std::unique_ptr<ceres::CostFunction> f(CrankPin::Create());
  auto r = Residuals(f.get(), {xd, dd, sd, xp, dp});
  EXPECT_NEAR(r[0], 2, 1e-12);
  EXPECT_NEAR(r[1], 1, 1e-12);
  EXPECT_NEAR(r[2], 0, 1e-12);
  EXPECT_NEAR(std::hypot(r[3], r[4]), 0.6, 1e-12);  // the part of d_p normal to d_d
}

TEST(CrankPin, GradientMatchesFiniteDifferences) {
  double xd[3] = {0.3, -0.2, 30.1}, dd[3] = {0.05, 0.99, -0.1}, sd[4] = {14, 3, 10.5, -1.2};
  double xp[3] = {9.5, 0.4, 28}, dp[3] = {0.1, 0.98, 0.05};
  std::unique_ptr<ceres::CostFunction> f(CrankPin::Create());
  EXPECT_TRUE(GradientsAgree(f.get(), {xd, dd, sd, xp, dp}));
}

}  // namespace
}  // namespace cogform
