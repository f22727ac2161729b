#include "constraints/equal_scalar.h"

#include <memory>

#include "support/gradient_check.h"

namespace cogform {
namespace {
using testing::GradientsAgree;
using testing::Residuals;

TEST(EqualScalar, ZeroWhenTheRadiiAgree) {
  double a[4] = {18.5, 10, 0, 0}, b[4] = {18.5, 12, 0, 0};
  std::unique_ptr<ceres::CostFunction> f(EqualScalar::Create(slot::kRadius));
  EXPECT_NEAR(Residuals(f.get(), {a, b})[0], 0, 1e-14);
}

TEST(EqualScalar, SignedDifferenceOfTheNamedSlotOnly) {
  double a[4] = {20, 10, 0, 0}, b[4] = {17.25, 3, 0, 0};
  std::unique_ptr<ceres::CostFunction> f(EqualScalar::Create(slot::kRadius));
  EXPECT_NEAR(Residuals(f.get(), {a, b})[0], 2.75, 1e-14);
  std::unique_ptr<ceres::CostFunction> g(EqualScalar::Create(slot::kLength));
  EXPECT_NEAR(Residuals(g.get(), {a, b})[0], 7, 1e-14);
}

TEST(EqualScalar, GradientMatchesFiniteDifferences) {
  double a[4] = {20, 10, 3, 1}, b[4] = {17.25, 3, 5, 2};
  std::unique_ptr<ceres::CostFunction> f(EqualScalar::Create(slot::kTeeth));
  EXPECT_TRUE(GradientsAgree(f.get(), {a, b}));
}

}  // namespace
}  // namespace cogform
