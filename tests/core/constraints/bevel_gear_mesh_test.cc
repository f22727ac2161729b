#include "constraints/bevel_gear_mesh.h"

#include <cmath>
#include <memory>

#include "support/gradient_check.h"

namespace cogform {
namespace {
using testing::GradientsAgree;
using testing::MaxAbs;
using testing::Residuals;

TEST(BevelGearMesh, ZeroForAPairWhosePitchConesShareTheirApex) {
  // 12 and 24 teeth at module 1: pitch radii 6 and 12. Apex at (10, 0, 30); gear a on the x
  // shaft 12 mm short of it, gear b on the vertical shaft 6 mm below it.
  double xa[3] = {-2, 0, 30}, da[3] = {1, 0, 0}, sa[4] = {6, 4, 12, 1};
  double xb[3] = {10, 0, 24}, db[3] = {0, 0, 1}, sb[4] = {12, 4, 24, 1};
  std::unique_ptr<ceres::CostFunction> f(BevelGearMesh::Create());
  EXPECT_LT(MaxAbs(Residuals(f.get(), {xa, da, sa, xb, db, sb})), 1e-14);
}

TEST(BevelGearMesh, KnownViolations) {
  // Gear b 1 mm too low, shafts 60 degrees apart, modules 1 and 0.8.
  double c = std::cos(M_PI / 3), s = std::sin(M_PI / 3);
  double xa[3] = {-2, 0, 30}, da[3] = {1, 0, 0}, sa[4] = {6, 4, 12, 1};
  double xb[3] = {10, 0, 23}, db[3] = {c, 0, s}, sb[4] = {12, 4, 30, 1};
  std::unique_ptr<ceres::CostFunction> f(BevelGearMesh::Create());
  auto r = Residuals(f.get(), {xa, da, sa, xb, db, sb});
  EXPECT_NEAR(r[0], (-2 + 12) - (10 + 6 * c), 1e-14);
  EXPECT_NEAR(r[1], 0, 1e-14);
  EXPECT_NEAR(r[2], 30 - (23 + 6 * s), 1e-14);
  EXPECT_NEAR(r[3], c, 1e-14);
  EXPECT_NEAR(r[4], (6.0 / 12 - 12.0 / 30) * 2, 1e-14);
}

TEST(BevelGearMesh, GradientMatchesFiniteDifferences) {
  double xa[3] = {-2.1, 0.2, 30.3}, da[3] = {0.99, 0.05, 0.1}, sa[4] = {6, 4, 12.5, 1};
  double xb[3] = {10.2, -0.1, 24.4}, db[3] = {0.1, -0.05, 0.99}, sb[4] = {12, 4, 23, 1};
  std::unique_ptr<ceres::CostFunction> f(BevelGearMesh::Create());
  EXPECT_TRUE(GradientsAgree(f.get(), {xa, da, sa, xb, db, sb}));
}

}  // namespace
}  // namespace cogform
