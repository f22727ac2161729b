#include "constraints/axle_capacity.h"

#include <memory>

#include "support/gradient_check.h"

namespace cogform {
namespace {
using testing::GradientsAgree;
using testing::Residuals;

TEST(AxleCapacity, ZeroWhenEverythingFits) {
  double axle[4] = {1.5, 30, 0, 0}, w1[4] = {20, 10, 0, 0}, w2[4] = {20, 10, 0, 0}, g[4] = {8, 4, 16, 1};
  std::unique_ptr<ceres::CostFunction> f(AxleCapacity::Create(3, 0.5));
  EXPECT_EQ(Residuals(f.get(), {axle, w1, w2, g})[0], 0);
}

TEST(AxleCapacity, ShortfallWhenTooShort) {
  // 10 + 10 + 4 mm of parts and two 0.5 mm gaps need 25 mm; the axle has 20.
  double axle[4] = {1.5, 20, 0, 0}, w1[4] = {20, 10, 0, 0}, w2[4] = {20, 10, 0, 0}, g[4] = {8, 4, 16, 1};
  std::unique_ptr<ceres::CostFunction> f(AxleCapacity::Create(3, 0.5));
  EXPECT_NEAR(Residuals(f.get(), {axle, w1, w2, g})[0], -5, 1e-14);
  EXPECT_TRUE(GradientsAgree(f.get(), {axle, w1, w2, g}));
}

}  // namespace
}  // namespace cogform
