#include "constraints/part_side.h"

#include <memory>

#include "support/gradient_check.h"

namespace cogform {
namespace {
using testing::GradientsAgree;
using testing::MaxAbs;
using testing::Residuals;

// A 2.5 mm handle (radius 2.5) that must keep to x >= 85 + margin.
PartSide Handle(double margin) {
  PartSide side{{ComponentKind::kHandle, MakeSamples(ComponentKind::kHandle, 2.5, 2.5)}, {85, 0, 0}, {1, 0, 0}, margin, 1.0};
  return side;
}

TEST(PartSide, ZeroOnItsSideOfTheCut) {
  std::unique_ptr<ceres::CostFunction> f(PartSide::Create(Handle(0.15)));
  double x[3] = {90, 8, 30}, d[3] = {1, 0, 0}, s[4] = {2.5, 2.5, 0, 0};
  EXPECT_EQ(MaxAbs(Residuals(f.get(), {x, d, s})), 0);
}

TEST(PartSide, HowFarTheDeepestSampleCrossesTheCut) {
  std::unique_ptr<ceres::CostFunction> f(PartSide::Create(Handle(0.15)));
  // The handle's axis runs along x: its end face reaches 1.25 mm towards the cut, from x = 86.
  double x[3] = {86, 8, 30}, d[3] = {1, 0, 0}, s[4] = {2.5, 2.5, 0, 0};
  double reach = 0;
  for (const auto& c : MakeSamples(ComponentKind::kHandle, 2.5, 2.5)) {
    double p[3], rho;
    SampleWorld(ComponentKind::kHandle, c, x, d, s, p, &rho);
    reach = std::max(reach, rho + 85 - p[0]);
  }
  ASSERT_GT(reach, -1) << "the samples must come near the cut for the case to mean something";
  EXPECT_NEAR(MaxAbs(Residuals(f.get(), {x, d, s})), reach + 0.15, 1e-12);
}

TEST(PartSide, GradientMatchesFiniteDifferencesAcrossTheCut) {
  std::unique_ptr<ceres::CostFunction> f(PartSide::Create(Handle(0.15)));
  double x[3] = {85.5, 8, 30}, d[3] = {0.9993, 0.03, 0.02}, s[4] = {2.5, 2.5, 0, 0};
  ASSERT_GT(MaxAbs(Residuals(f.get(), {x, d, s})), 0.1);
  EXPECT_TRUE(GradientsAgree(f.get(), {x, d, s}, 1e-6));
}

}  // namespace
}  // namespace cogform
