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
  std::unique_ptr<ceres::CostFunction> f(LinearSpeed::Create({0, 1, 2, 3, 4}, {}, 20.0 * 0.5 * 10 / 18, 5));
  EXPECT_NEAR(Residuals(f.get(), {w, p, a, b, r})[0], 0, 1e-13);
}

TEST(LinearSpeed, DifferentWheelsNeedDifferentRatios) {
  // Paper Fig. 5: a 30 mm wheel through 10 -> 30 rolls as fast as a 20 mm wheel through 10 -> 20.
  double big[4] = {30, 10, 0, 0}, g1[4] = {5, 4, 10, 1}, g2[4] = {15, 4, 30, 1};
  double small[4] = {20, 10, 0, 0}, g3[4] = {5, 4, 10, 1}, g4[4] = {10, 4, 20, 1};
  std::unique_ptr<ceres::CostFunction> f(LinearSpeed::Create({0, 1, 2}, {3, 4, 5}, 0, 6));
  EXPECT_NEAR(Residuals(f.get(), {big, g1, g2, small, g3, g4})[0], 0, 1e-13);
  g4[2] = 25;  // now the small wheel is slower: 20 * 10/25 = 8 against 10
  EXPECT_NEAR(Residuals(f.get(), {big, g1, g2, small, g3, g4})[0], 2, 1e-13);
  EXPECT_TRUE(GradientsAgree(f.get(), {big, g1, g2, small, g3, g4}));
}

// An idler drives and is driven (10 -> 15 -> 20 turns like 10 -> 20) and two wheels share their
// first gear: each part is one block, named by the trains as often as they pass it.
TEST(LinearSpeed, AnIdlerAndASharedGearAreOneBlockEach) {
  double w1[4] = {20, 10, 0, 0}, w2[4] = {20, 10, 0, 0}, pinion[4] = {5, 4, 10, 1}, idler[4] = {7.5, 4, 15, 1},
         gear[4] = {10, 4, 20, 1};
  // blocks: w1, pinion, idler, gear, w2; w1 through pinion -> idler -> gear, w2 through pinion -> gear.
  std::unique_ptr<ceres::CostFunction> f(LinearSpeed::Create({0, 1, 2, 2, 3}, {4, 1, 3}, 0, 5));
  EXPECT_NEAR(Residuals(f.get(), {w1, pinion, idler, gear, w2})[0], 0, 1e-13);
  idler[2] = 40;  // an idler's count does not change the ratio
  EXPECT_NEAR(Residuals(f.get(), {w1, pinion, idler, gear, w2})[0], 0, 1e-13);
  EXPECT_TRUE(GradientsAgree(f.get(), {w1, pinion, idler, gear, w2}));
}

}  // namespace
}  // namespace cogform
