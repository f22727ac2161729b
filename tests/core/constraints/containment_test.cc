#include "constraints/containment.h"

#include <memory>

#include "support/gradient_check.h"
#include "support/shapes.h"

namespace cogform {
namespace {
using testing::GradientsAgree;
using testing::MaxAbs;
using testing::Residuals;

class ContainmentTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto grid = SdfGrid::Build(testing::MakeBox({-40, -40, -40}, {40, 40, 40}), {0.5, 256, 10});
    ASSERT_TRUE(grid.ok()) << grid.error().message;
    grid_ = std::make_unique<SdfGrid>(std::move(*grid));
  }
  Containment Term(double clearance) {
    return Containment{{ComponentKind::kSpurGear, MakeSamples(ComponentKind::kSpurGear, 4, 11)}, grid_.get(), clearance, 1.0};
  }
  std::unique_ptr<SdfGrid> grid_;
};

TEST_F(ContainmentTest, ZeroDeepInside) {
  std::unique_ptr<ceres::CostFunction> f(Containment::Create(Term(2.0)));
  double x[3] = {0, 0, 0}, d[3] = {0, 1, 0}, s[4] = {10, 4, 20, 1};
  EXPECT_EQ(MaxAbs(Residuals(f.get(), {x, d, s})), 0);
}

TEST_F(ContainmentTest, ExcessNearAFace) {
  // Gear axis along Y, rim reaching x = 30 + 11 = 41: 1 mm through the face at x = 40, plus 2 mm
  // of clearance wanted.
  std::unique_ptr<ceres::CostFunction> f(Containment::Create(Term(2.0)));
  double x[3] = {30, 0, 0}, d[3] = {0, 1, 0}, s[4] = {10, 4, 20, 1};
  EXPECT_NEAR(MaxAbs(Residuals(f.get(), {x, d, s})), 3.0, 0.02);
}

TEST_F(ContainmentTest, GradientMatchesFiniteDifferences) {
  std::unique_ptr<ceres::CostFunction> f(Containment::Create(Term(2.0)));
  double x[3] = {29.3, 1.1, -3.2}, d[3] = {0.05, 0.99, 0.1}, s[4] = {10, 4, 20, 1};
  ASSERT_GT(MaxAbs(Residuals(f.get(), {x, d, s})), 0.5);
  // The trilinear interpolant's slope jumps at voxel faces; finite differences that straddle one
  // see the average of two slopes, hence the looser tolerance.
  EXPECT_TRUE(GradientsAgree(f.get(), {x, d, s}, 1e-2));
}

}  // namespace
}  // namespace cogform
