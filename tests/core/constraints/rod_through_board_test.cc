#include "constraints/rod_through_board.h"

#include <cmath>
#include <memory>

#include "support/gradient_check.h"

namespace cogform {
namespace {
using testing::GradientsAgree;
using testing::MaxAbs;
using testing::Residuals;

TEST(RodThroughBoard, ZeroForARodAlongTheNormalThroughThePlate) {
  // Board at x = 70 with its normal along x, radius 6; a 40 mm rod of width 3 along x, 2 mm off
  // the board's centre.
  double xb[3] = {70, 8, 30}, db[3] = {1, 0, 0}, sb[4] = {6, 3, 0, 0};
  double xr[3] = {60, 8, 32}, dr[3] = {1, 0, 0}, sr[4] = {40, 3, 0, 0};
  std::unique_ptr<ceres::CostFunction> f(RodThroughBoard::Create(0));
  EXPECT_LT(MaxAbs(Residuals(f.get(), {xb, db, sb, xr, dr, sr})), 1e-14);
}

TEST(RodThroughBoard, KnownViolations) {
  double xb[3] = {70, 8, 30}, db[3] = {1, 0, 0}, sb[4] = {6, 3, 0, 0};
  // 6 mm off the centre (1.5 beyond the hole's reach), tilted 0.6, and ending 5 mm short.
  double xr[3] = {45, 8, 36}, dr[3] = {0.8, 0, 0.6}, sr[4] = {40, 3, 0, 0};
  std::unique_ptr<ceres::CostFunction> f(RodThroughBoard::Create(0));
  auto r = Residuals(f.get(), {xb, db, sb, xr, dr, sr});
  EXPECT_NEAR(std::hypot(r[0], r[1]), 0.6, 1e-12);
  EXPECT_NEAR(r[2], 6 - 1.5 - 6, 1e-12);
  EXPECT_EQ(r[3], 0);  // (x_b - x_r) . d_r = 16.4 of the 20 the half rod reaches: still spans
  double short_rod[4] = {30, 3, 0, 0};  // half length 15 < 16.4
  r = Residuals(f.get(), {xb, db, sb, xr, dr, short_rod});
  EXPECT_NEAR(r[3], 15 - (25 * 0.8 - 6 * 0.6), 1e-12);
}

TEST(RodThroughBoard, GradientMatchesFiniteDifferences) {
  double xb[3] = {70.1, 8.2, 30}, db[3] = {0.99, 0.05, 0.1}, sb[4] = {6, 3, 0, 0};
  double xr[3] = {51, 8.1, 34.9}, dr[3] = {0.98, 0.1, -0.05}, sr[4] = {40, 3, 0, 0};  // rim hinge active
  std::unique_ptr<ceres::CostFunction> f(RodThroughBoard::Create(0));
  EXPECT_TRUE(GradientsAgree(f.get(), {xb, db, sb, xr, dr, sr}));
}

}  // namespace
}  // namespace cogform
