#include "constraints/midplane_symmetry.h"

#include <memory>

#include "support/gradient_check.h"

namespace cogform {
namespace {
using testing::GradientsAgree;
using testing::Residuals;

TEST(MidplaneSymmetry, ZeroOnTheMidplane) {
  double s[3] = {-55, 0, 30}, a[3] = {-55, -35, 20}, b[3] = {-55, 35, 20};
  std::unique_ptr<ceres::CostFunction> f(MidplaneSymmetry::Create());
  EXPECT_NEAR(Residuals(f.get(), {s, a, b})[0], 0, 1e-14);
}

TEST(MidplaneSymmetry, SignedOffsetAlongTheLineBetween) {
  double s[3] = {-55, 3, 30}, a[3] = {-55, -35, 20}, b[3] = {-55, 35, 20};
  std::unique_ptr<ceres::CostFunction> f(MidplaneSymmetry::Create());
  EXPECT_NEAR(Residuals(f.get(), {s, a, b})[0], 3, 1e-14);
}

TEST(MidplaneSymmetry, GradientMatchesFiniteDifferences) {
  double s[3] = {-50, 3, 30}, a[3] = {-55, -35, 20}, b[3] = {-52, 36, 21};
  std::unique_ptr<ceres::CostFunction> f(MidplaneSymmetry::Create());
  EXPECT_TRUE(GradientsAgree(f.get(), {s, a, b}));
}

}  // namespace
}  // namespace cogform
