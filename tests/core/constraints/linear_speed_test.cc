#include "constraints/linear_speed.h"

#include <memory>

#include "support/gradient_check.h"

namespace cogform {
namespace {
using testing::GradientsAgree;
using testing::Residuals;

// Wheel radius 20 through pinion 10 -> 20 and 10 -> 18: v = 20 * (10/20) * (10/18).
TEST(LinearSpeed, ZeroAtTheTargetSpeed) {
  double w[4] = {20, 10, 0, 0}, p[4] = {5, 4, 10, 1}, a[4] = {10, 4, 20, 1}, b[4] = {5, 4, 10, 1}, r[4] = {9, 4, 18, 1};
  std::unique_ptr<ceres::CostFunction> f(LinearSpeed::Create(2, -1, 20.0 * 0.5 * 10 / 18));
  EXPECT_NEAR(Residuals(f.get(), {w, p, a, b, r})[0], 0, 1e-13);
}

TEST(LinearSpeed, DifferentWheelsNeedDifferentRatios) {
  // Paper Fig. 5: a 30 mm wheel through 10 -> 30 rolls as fast as a 20 mm wheel through 10 -> 20.
  double big[4] = {30, 10, 0, 0}, g1[4] = {5, 4, 10, 1}, g2[4] = {15, 4, 30, 1};
  double small[4] = {20, 10, 0, 0}, g3[4] = {5, 4, 10, 1}, g4[4] = {10, 4, 20, 1};
  std::unique_ptr<ceres::CostFunction> f(LinearSpeed::Create(1, 1, 0));
  EXPECT_NEAR(Residuals(f.get(), {big, g1, g2, small, g3, g4})[0], 0, 1e-13);
  g4[2] = 25;  // now the small wheel is slower: 20 * 10/25 = 8 against 10
  EXPECT_NEAR(Residuals(f.get(), {big, g1, g2, small, g3, g4})[0], 2, 1e-13);
  EXPECT_TRUE(GradientsAgree(f.get(), {big, g1, g2, small, g3, g4}));
}

}  // namespace
}  // namespace cogform
