#include "constraints/elliptic_gear_mesh.h"

#include <cmath>
#include <memory>

#include "support/gradient_check.h"

namespace cogform {
namespace {
using testing::GradientsAgree;
using testing::MaxAbs;
using testing::Residuals;

// For axes along +z the frame is u = +y, v = -x: a direction (x, y) has phase atan2(-x, y).
double PhaseOf(double x, double y) { return std::atan2(-x, y); }

TEST(EllipticGearMesh, ZeroForAPairInPhase) {
  // a = 10, e = 0.5, foci 20 mm apart. a's periapsis faces b, b's apoapsis faces a.
  double xa[3] = {0, 0, 5}, da[3] = {0, 0, 1}, sa[4] = {10, 4, 0.5, PhaseOf(1, 0)};
  double xb[3] = {20, 0, 5}, db[3] = {0, 0, 1}, sb[4] = {10, 4, 0.5, PhaseOf(1, 0)};
  std::unique_ptr<ceres::CostFunction> f(EllipticGearMesh::Create());
  EXPECT_LT(MaxAbs(Residuals(f.get(), {xa, da, sa, xb, db, sb})), 1e-12);
  // A quarter turn of a (alpha = 90 degrees) needs b at beta = -2 atan(k), k = 1/3.
  sa[3] = PhaseOf(0, -1);
  double beta = -2 * std::atan(1.0 / 3);
  // b's apoapsis q = R(-beta) (-x); its periapsis is -q.
  double qx = -std::cos(-beta), qy = -std::sin(-beta);
  sb[3] = PhaseOf(-qx, -qy);
  EXPECT_LT(MaxAbs(Residuals(f.get(), {xa, da, sa, xb, db, sb})), 1e-12);
}

TEST(EllipticGearMesh, KnownViolations) {
  double xa[3] = {0, 0, 5}, da[3] = {0, 0, 1}, sa[4] = {10, 4, 0.5, PhaseOf(1, 0)};
  double xb[3] = {21, 0, 6}, db[3] = {0, 0, 1}, sb[4] = {9, 4, 0.4, PhaseOf(0, 1)};
  std::unique_ptr<ceres::CostFunction> f(EllipticGearMesh::Create());
  auto r = Residuals(f.get(), {xa, da, sa, xb, db, sb});
  EXPECT_NEAR(r[2], -1, 1e-12);                                // 1 mm out of plane
  EXPECT_NEAR(r[3], std::sqrt(21.0 * 21 + 1) - 20, 1e-12);     // foci 21.02 mm apart, not 20
  EXPECT_NEAR(r[4], 1, 1e-14);
  EXPECT_NEAR(r[5], 0.1, 1e-14);
  // alpha = 0 (almost: the centre line tilts out of the plane) and b's apoapsis at -y,
  // a quarter turn from the line back to a: beta = -90 degrees about +z.
  double alpha, beta;
  EllipticContactAngles(xa, da, sa, xb, db, sb, &alpha, &beta);
  EXPECT_NEAR(alpha, 0, 1e-12);
  EXPECT_NEAR(beta, -M_PI / 2, 1e-12);
  EXPECT_NEAR(r[6], std::sin(beta / 2) * 10, 1e-12);
}

TEST(EllipticGearMesh, GradientMatchesFiniteDifferences) {
  double xa[3] = {0.2, 0.1, 5}, da[3] = {0.05, 0.02, 0.99}, sa[4] = {10, 4, 0.5, 0.4};
  double xb[3] = {19.5, 1, 5.3}, db[3] = {-0.03, 0.04, 0.99}, sb[4] = {10.2, 4, 0.45, 2.1};
  std::unique_ptr<ceres::CostFunction> f(EllipticGearMesh::Create());
  EXPECT_TRUE(GradientsAgree(f.get(), {xa, da, sa, xb, db, sb}));
}

}  // namespace
}  // namespace cogform
