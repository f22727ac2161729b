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
TEST(CrankPin, ZeroWithThePinThroughTheCrankPointAndReachingTheDisk) {
  double xd[3] = {0, 0, 30}, dd[3] = {0, 1, 0}, sd[4] = {14, 3, 10, -M_PI / 2};
  double xp[3] = {10, 5, 30}, dp[3] = {0, 1, 0}, sp[4] = {1, 12, 0, 0};  // its near end 1 mm behind the mid-plane
  std::unique_ptr<ceres::CostFunction> f(CrankPin::Create(0));
  EXPECT_LT(MaxAbs(Residuals(f.get(), {xd, dd, sd, xp, dp, sp})), 1e-14);
  double sticking_out[3] = {10, 5.5, 30};  // its near end 0.5 mm behind the disk's mid-plane, within the disk
  EXPECT_LT(MaxAbs(Residuals(f.get(), {xd, dd, sd, sticking_out, dp, sp})), 1e-14);
  sd[3] = 0;  // phase 0: the crank points along u = -z
  double below[3] = {0, -5, 20};  // on the other side of the disk
  EXPECT_LT(MaxAbs(Residuals(f.get(), {xd, dd, sd, below, dp, sp})), 1e-14);
}

TEST(CrankPin, KnownViolations) {
  double xd[3] = {0, 0, 30}, dd[3] = {0, 1, 0}, sd[4] = {14, 3, 10, -M_PI / 2};
  double xp[3] = {12, 1, 29}, dp[3] = {0.6, 0.8, 0}, sp[4] = {1, 12, 0, 0};  // 2 mm out, 1 mm low, tilted
  std::unique_ptr<ceres::CostFunction> f(CrankPin::Create(0));
  auto r = Residuals(f.get(), {xd, dd, sd, xp, dp, sp});
  EXPECT_NEAR(std::hypot(r[0], r[1]), std::sqrt(5.0), 1e-12);  // (2, 0, -1) off the crank line
  EXPECT_NEAR(std::hypot(r[2], r[3]), 0.6, 1e-12);            // the part of d_p normal to d_d
  EXPECT_NEAR(r[4], 0, 1e-12);                                 // 1 mm along the axis: it reaches
  double away[3] = {10, -8, 30};  // 8 mm along the axis with 6 mm of pin each side: 2 mm short
  r = Residuals(f.get(), {xd, dd, sd, away, dd, sp});
  EXPECT_NEAR(MaxAbs({r[0], r[1], r[2], r[3]}), 0, 1e-12);
  EXPECT_NEAR(r[4], -2, 1e-12);
  EXPECT_NEAR(r[5], 0, 1e-12);
  std::unique_ptr<ceres::CostFunction> aiming(CrankPin::Create(0.5));  // the solver aims 0.5 inside
  EXPECT_NEAR(Residuals(aiming.get(), {xd, dd, sd, away, dd, sp})[4], -2.5, 1e-12);
  // 3 mm along the axis: the near end is 3 mm behind the mid-plane, 1.5 mm out of the disk's
  // back face (thickness 3), where its turning would sweep a ring.
  double through[3] = {10, 3, 30};
  r = Residuals(f.get(), {xd, dd, sd, through, dd, sp});
  EXPECT_NEAR(r[4], 0, 1e-12);
  EXPECT_NEAR(r[5], -1.5, 1e-12);
  EXPECT_NEAR(Residuals(aiming.get(), {xd, dd, sd, through, dd, sp})[5], -2, 1e-12);
}

TEST(CrankPin, GradientMatchesFiniteDifferences) {
  double xd[3] = {0.3, -0.2, 30.1}, dd[3] = {0.05, 0.99, -0.1}, sd[4] = {14, 3, 10.5, -1.2};
  double xp[3] = {9.5, 7.4, 28}, dp[3] = {0.1, 0.98, 0.05}, sp[4] = {1, 12, 0, 0};
  std::unique_ptr<ceres::CostFunction> f(CrankPin::Create(0));
  EXPECT_TRUE(GradientsAgree(f.get(), {xd, dd, sd, xp, dp, sp}));
}

}  // namespace
}  // namespace cogform
