#include "constraints/scalar_ratio.h"

#include <memory>

#include "support/gradient_check.h"

namespace cogform {
namespace {
using testing::GradientsAgree;
using testing::Residuals;

TEST(ScalarRatio, ZeroWhenTheRadiiAgree) {
  double a[4] = {18.5, 10, 0, 0}, b[4] = {18.5, 12, 0, 0};
  std::unique_ptr<ceres::CostFunction> f(ScalarRatio::Create(slot::kRadius, slot::kRadius, 1));
  EXPECT_NEAR(Residuals(f.get(), {a, b})[0], 0, 1e-14);
}

TEST(ScalarRatio, SignedDifferenceOfTheNamedSlotOnly) {
  double a[4] = {20, 10, 0, 0}, b[4] = {17.25, 3, 0, 0};
  std::unique_ptr<ceres::CostFunction> f(ScalarRatio::Create(slot::kRadius, slot::kRadius, 1));
  EXPECT_NEAR(Residuals(f.get(), {a, b})[0], 2.75, 1e-14);
  std::unique_ptr<ceres::CostFunction> g(ScalarRatio::Create(slot::kLength, slot::kLength, 1));
  EXPECT_NEAR(Residuals(g.get(), {a, b})[0], 7, 1e-14);
}

TEST(ScalarRatio, ZeroAtTheRatioAndSignedAwayFromIt) {
  // A 30 mm link held at 5 times a 6 mm crank: the crank grown to 8 wants the link at 40.
  double link[4] = {30, 2.5, 0, 0}, disk[4] = {10, 3, 6, 0};
  std::unique_ptr<ceres::CostFunction> f(ScalarRatio::Create(slot::kBarLength, slot::kCrankRadius, 5.0));
  EXPECT_NEAR(Residuals(f.get(), {link, disk})[0], 0, 1e-14);
  disk[2] = 8;
  EXPECT_NEAR(Residuals(f.get(), {link, disk})[0], -10, 1e-14);
}

TEST(ScalarRatio, TwoScalarsOfOnePartShareTheirBlock) {
  double disk[4] = {12, 3, 6, 0};  // radius 12, crank radius 6
  std::unique_ptr<ceres::CostFunction> f(ScalarRatioWithinPart::Create(slot::kRadius, slot::kCrankRadius, 2.0));
  EXPECT_EQ(f->parameter_block_sizes().size(), 1u);
  EXPECT_NEAR(Residuals(f.get(), {disk})[0], 0, 1e-14);
  disk[0] = 13;
  EXPECT_NEAR(Residuals(f.get(), {disk})[0], 1, 1e-14);
  EXPECT_TRUE(GradientsAgree(f.get(), {disk}));
}

TEST(AxisDistanceRatio, ZeroAtTheRatioWhateverTheOffsetAlongTheAxis) {
  // An axle along +y through the origin; a pivot 30 mm off it in x, 40 in z and anywhere in y.
  double xa[3] = {0, 0, 0}, da[3] = {0, 1, 0}, xb[3] = {30, 12, 40}, crank[4] = {10, 3, 5, 0};
  std::unique_ptr<ceres::CostFunction> f(AxisDistanceRatio::Create(slot::kCrankRadius, 10.0));  // 50 = 10 * 5
  EXPECT_NEAR(Residuals(f.get(), {xa, da, xb, crank})[0], 0, 1e-12);
  xb[1] = -7;
  EXPECT_NEAR(Residuals(f.get(), {xa, da, xb, crank})[0], 0, 1e-12);
  crank[2] = 6;  // the crank grown: the pivot is 10 mm too near
  EXPECT_NEAR(Residuals(f.get(), {xa, da, xb, crank})[0], -10, 1e-12);
}

TEST(AxisDistanceRatio, GradientMatchesFiniteDifferences) {
  double xa[3] = {1, -2, 0.5}, da[3] = {0.1, 0.99, -0.0995}, xb[3] = {30, 12, 40}, s[4] = {10, 3, 5, 0};
  std::unique_ptr<ceres::CostFunction> f(AxisDistanceRatio::Create(slot::kCrankRadius, 9.0));
  EXPECT_TRUE(GradientsAgree(f.get(), {xa, da, xb, s}));
}

TEST(ScalarRatio, GradientMatchesFiniteDifferences) {
  double a[4] = {20, 10, 3, 1}, b[4] = {17.25, 3, 5, 2};
  std::unique_ptr<ceres::CostFunction> f(ScalarRatio::Create(slot::kTeeth, slot::kRadius, 0.7));
  EXPECT_TRUE(GradientsAgree(f.get(), {a, b}));
}

}  // namespace
}  // namespace cogform
