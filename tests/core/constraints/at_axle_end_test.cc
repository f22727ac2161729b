#include "constraints/at_axle_end.h"

#include <memory>

#include "support/gradient_check.h"

namespace cogform {
namespace {
using testing::GradientsAgree;
using testing::Residuals;

TEST(AtAxleEnd, ZeroForAWheelFlushWithTheEnd) {
  double xa[3] = {0, 0, 20}, da[3] = {0, 1, 0}, sa[4] = {1.5, 80, 0, 0};
  double xb[3] = {0, -35, 20}, sb[4] = {20, 10, 0, 0};  // 10 mm wheel, outer face at -40
  std::unique_ptr<ceres::CostFunction> f(AtAxleEnd::Create(-1));
  EXPECT_NEAR(Residuals(f.get(), {xa, da, sa, xb, sb})[0], 0, 1e-14);
}

TEST(AtAxleEnd, KnownOffset) {
  double xa[3] = {0, 0, 20}, da[3] = {0, 1, 0}, sa[4] = {1.5, 80, 0, 0};
  double xb[3] = {0, 33, 20}, sb[4] = {20, 10, 0, 0};
  std::unique_ptr<ceres::CostFunction> f(AtAxleEnd::Create(1));
  EXPECT_NEAR(Residuals(f.get(), {xa, da, sa, xb, sb})[0], -2, 1e-14);
}

TEST(AtAxleEnd, GradientMatchesFiniteDifferences) {
  double xa[3] = {1, 2, 20}, da[3] = {0.1, 0.99, 0.05}, sa[4] = {1.5, 80, 0, 0};
  double xb[3] = {0, 33, 21}, sb[4] = {20, 10, 0, 0};
  std::unique_ptr<ceres::CostFunction> f(AtAxleEnd::Create(1));
  EXPECT_TRUE(GradientsAgree(f.get(), {xa, da, sa, xb, sb}));
}

}  // namespace
}  // namespace cogform
