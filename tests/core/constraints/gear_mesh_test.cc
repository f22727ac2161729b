#include "constraints/gear_mesh.h"

#include <cmath>
#include <memory>

#include "support/gradient_check.h"

namespace cogform {
namespace {
using testing::GradientsAgree;
using testing::MaxAbs;
using testing::Residuals;

TEST(GearMesh, ZeroForTwoMeshingGears) {
  // 10 and 20 teeth at module 1: pitch radii 5 and 10, centres 15 mm apart, coplanar.
  double xa[3] = {0, 2, 25}, da[3] = {0, 1, 0}, sa[4] = {5, 4, 10, 1};
  double xb[3] = {9, 2, 37}, db[3] = {0, -1, 0}, sb[4] = {10, 4, 20, 1};
  std::unique_ptr<ceres::CostFunction> f(GearMesh::Create());
  EXPECT_LT(MaxAbs(Residuals(f.get(), {xa, da, sa, xb, db, sb})), 1e-14);
}

TEST(GearMesh, KnownViolations) {
  double xa[3] = {0, 0, 0}, da[3] = {0, 1, 0}, sa[4] = {5, 4, 10, 1};
  double xb[3] = {16, 1, 0}, db[3] = {0, 1, 0}, sb[4] = {10, 4, 25, 1};
  std::unique_ptr<ceres::CostFunction> f(GearMesh::Create());
  auto r = Residuals(f.get(), {xa, da, sa, xb, db, sb});
  EXPECT_NEAR(r[2], -1, 1e-14);                                 // 1 mm out of plane
  EXPECT_NEAR(r[3], std::sqrt(16.0 * 16 + 1) - 15, 1e-12);      // centre distance
  EXPECT_NEAR(r[4], (5.0 / 10 - 10.0 / 25) * 2, 1e-14);          // modules 1 and 0.8
}

TEST(GearMesh, GradientMatchesFiniteDifferences) {
  double xa[3] = {0.2, 0.1, 0.3}, da[3] = {0.05, 0.99, 0.1}, sa[4] = {5, 4, 10, 1};
  double xb[3] = {14, 1, 2}, db[3] = {0.1, 0.98, -0.1}, sb[4] = {10, 4, 21, 1};
  std::unique_ptr<ceres::CostFunction> f(GearMesh::Create());
  EXPECT_TRUE(GradientsAgree(f.get(), {xa, da, sa, xb, db, sb}));
}

}  // namespace
}  // namespace cogform
