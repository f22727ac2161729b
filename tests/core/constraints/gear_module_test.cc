#include "constraints/gear_module.h"

#include <memory>

#include "support/gradient_check.h"

namespace cogform {
namespace {
using testing::GradientsAgree;
using testing::Residuals;

TEST(GearModule, ZeroWhenRadiusMatchesTeeth) {
  double s[4] = {7.5, 4, 10, 1.5};
  std::unique_ptr<ceres::CostFunction> f(GearModule::Create());
  EXPECT_NEAR(Residuals(f.get(), {s})[0], 0, 1e-15);
}

TEST(GearModule, KnownViolation) {
  double s[4] = {8, 4, 12, 1};
  std::unique_ptr<ceres::CostFunction> f(GearModule::Create());
  EXPECT_NEAR(Residuals(f.get(), {s})[0], 2, 1e-15);
}

TEST(GearModule, GradientMatchesFiniteDifferences) {
  double s[4] = {8, 4, 12.3, 1.1};
  std::unique_ptr<ceres::CostFunction> f(GearModule::Create());
  EXPECT_TRUE(GradientsAgree(f.get(), {s}));
}

}  // namespace
}  // namespace cogform
