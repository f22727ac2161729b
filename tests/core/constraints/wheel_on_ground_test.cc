#include "constraints/wheel_on_ground.h"

#include <memory>

#include "support/gradient_check.h"

namespace cogform {
namespace {
using testing::GradientsAgree;
using testing::MaxAbs;
using testing::Residuals;

TEST(WheelOnGround, ZeroForAWheelStandingOnTheGround) {
  double xw[3] = {55, 35, 20}, dw[3] = {0, 1, 0}, sw[4] = {20, 10, 0, 0};
  double xg[3] = {0, 0, 0}, dg[3] = {0, 0, 1};
  std::unique_ptr<ceres::CostFunction> f(WheelOnGround::Create());
  EXPECT_LT(MaxAbs(Residuals(f.get(), {xw, dw, sw, xg, dg})), 1e-15);
}

TEST(WheelOnGround, KnownLiftAndTilt) {
  double xw[3] = {55, 35, 22}, dw[3] = {0, 0.6, 0.8}, sw[4] = {20, 10, 0, 0};
  double xg[3] = {0, 0, 0}, dg[3] = {0, 0, 1};
  std::unique_ptr<ceres::CostFunction> f(WheelOnGround::Create());
  auto r = Residuals(f.get(), {xw, dw, sw, xg, dg});
  EXPECT_NEAR(r[0], 0.8, 1e-15);
  EXPECT_NEAR(r[1], 2, 1e-15);
}

TEST(WheelOnGround, GradientMatchesFiniteDifferences) {
  double xw[3] = {55, 35, 22}, dw[3] = {0.1, 0.9, 0.2}, sw[4] = {20, 10, 0, 0};
  double xg[3] = {0, 0, 0}, dg[3] = {0, 0, 1};
  std::unique_ptr<ceres::CostFunction> f(WheelOnGround::Create());
  EXPECT_TRUE(GradientsAgree(f.get(), {xw, dw, sw, xg, dg}));
}

}  // namespace
}  // namespace cogform
