// Proxy distances and component samples.
#include "geometry/proxy_sdf.h"

#include <gtest/gtest.h>

#include "geometry/surface_samples.h"

namespace cogform {
namespace {

TEST(ProxySdf, CylinderCapsuleAndHalfSpace) {
  double c[3] = {0, 0, 0}, d[3] = {0, 0, 1};
  double side[3] = {5, 0, 0}, cap[3] = {0, 0, 4}, edge[3] = {5, 0, 4}, inside[3] = {0, 0, 0};
  EXPECT_NEAR(CylinderDistance(side, c, d, 3.0, 2.0), 2, 1e-12);
  EXPECT_NEAR(CylinderDistance(cap, c, d, 3.0, 2.0), 2, 1e-12);
  EXPECT_NEAR(CylinderDistance(edge, c, d, 3.0, 2.0), std::hypot(2, 2), 1e-12);
  EXPECT_NEAR(CylinderDistance(inside, c, d, 3.0, 2.0), -2, 1e-9);  // SafeNorm floors |v| at 1e-12
  EXPECT_NEAR(CapsuleDistance(cap, c, d, 1.0, 2.0), 1, 1e-12);
  EXPECT_NEAR(HalfSpaceDistance(cap, c, d), 4, 1e-12);
}

TEST(SurfaceSamples, LieOnTheProxySurfaceOrAlongTheAxis) {
  double x[3] = {1, 2, 3}, d[3] = {0, 1, 0}, gear[4] = {10, 4, 20, 1};
  for (const auto& c : MakeSamples(ComponentKind::kSpurGear, 4, 11)) {
    double p[3], rho;
    SampleWorld(ComponentKind::kSpurGear, c, x, d, gear, p, &rho);
    EXPECT_EQ(rho, 0);
    EXPECT_LE(ProxyDistance(ComponentKind::kSpurGear, p, x, d, gear), 1e-9);
  }
  double axle[4] = {1.5, 40, 0, 0};
  auto chain = MakeSamples(ComponentKind::kAxle, 40, 1.5);
  EXPECT_GE(chain.size(), 27u);  // balls of 1.5 mm at most 2.25 mm apart over 40 mm
  for (const auto& c : chain) {
    double p[3], rho;
    SampleWorld(ComponentKind::kAxle, c, x, d, axle, p, &rho);
    EXPECT_NEAR(rho, 1.5, 1e-12);
    EXPECT_NEAR(p[0], 1, 1e-12);
    EXPECT_NEAR(p[2], 3, 1e-12);
  }
}

}  // namespace
}  // namespace cogform
