#include "geometry/component_mesh.h"

#include <gtest/gtest.h>

#include "geometry/mesh_check.h"

namespace cogform {
namespace {

ComponentState State(Eigen::Vector3d x, Eigen::Vector3d d, std::array<double, kScalarCount> s) {
  ComponentState c;
  for (int k = 0; k < 3; ++k) c.x[k] = x[k], c.d[k] = d[k];
  for (int k = 0; k < kScalarCount; ++k) c.s[k] = s[k];
  return c;
}

// The editor draws opaque parts with their back faces culled, so every kind's mesh must be a
// closed solid with its faces turned outwards (or draw nothing).
TEST(ComponentMesh, EveryKindIsAClosedSolidFacingOutwards) {
  for (int k = 0; k <= static_cast<int>(ComponentKind::kGroundPlane); ++k) {
    const ComponentKind kind = static_cast<ComponentKind>(k);
    for (double spin : {0.0, 0.7}) {
      Mesh m = ComponentMesh(kind, State({1, 2, 3}, Eigen::Vector3d(0.3, 1, 0.2).normalized(), {10, 4, 20, 1}), 32, spin);
      if (m.triangles.empty()) continue;
      const MeshCheck check = CheckMesh(m);
      EXPECT_TRUE(check.is_valid_solid()) << "kind " << k << " spin " << spin << ": " << check.Describe();
    }
  }
}

TEST(ComponentMesh, CylinderIsClosedOutwardAndHasTheRightVolume) {
  Mesh m = ComponentMesh(ComponentKind::kWheel, State({1, 2, 3}, {0, 1, 0}, {10, 4, 0, 0}), 64);
  EXPECT_TRUE(CheckMesh(m).is_closed());
  // A 64-gon prism: n/2 r^2 sin(2 pi / n) * length.
  double expected = 32 * 100 * std::sin(2 * M_PI / 64) * 4;
  EXPECT_NEAR(SignedVolume(m), expected, 1e-6);
  Box3 b = BoundingBox(m);
  EXPECT_NEAR(b.min.y(), 0, 1e-12);
  EXPECT_NEAR(b.max.y(), 4, 1e-12);
  EXPECT_NEAR(b.max.x(), 11, 1e-9);
}

TEST(ComponentMesh, GearHasItsTeethBetweenRootAndTipCircles) {
  Mesh m = ComponentMesh(ComponentKind::kSpurGear, State({0, 0, 0}, {0, 0, 1}, {10, 3, 20, 1}));
  EXPECT_TRUE(CheckMesh(m).is_closed());
  EXPECT_GT(SignedVolume(m), 0);
  double rmin = 1e9, rmax = 0;
  for (const auto& v : m.vertices) {
    double r = v.head<2>().norm();
    if (r < 1e-9) continue;  // cap centres
    rmin = std::min(rmin, r), rmax = std::max(rmax, r);
  }
  EXPECT_NEAR(rmax, 11, 1e-9);
  EXPECT_NEAR(rmin, 8.75, 1e-9);
  EXPECT_EQ(m.vertices.size(), 2u * (20 * 4 + 1));
}

TEST(ComponentMesh, PropellerIsTwoBladesWithinItsRadius) {
  Mesh m = ComponentMesh(ComponentKind::kPropeller, State({0, 0, 50}, {0, 0, 1}, {17, 3, 0, 0}));
  EXPECT_TRUE(CheckMesh(m).is_closed());
  EXPECT_GT(SignedVolume(m), 0);
  double rmax = 0;
  for (const auto& v : m.vertices) rmax = std::max(rmax, v.head<2>().norm());
  EXPECT_NEAR(rmax, 17, 1e-9);
  // Much less than the disc it sweeps: blades, not a disc.
  EXPECT_LT(SignedVolume(m), 0.5 * M_PI * 17 * 17 * 3);
}

TEST(ComponentMesh, RayHitsTheNearFaceAndMissesBeside) {
  Mesh m = ComponentMesh(ComponentKind::kSteering, State({0, 0, 0}, {1, 0, 0}, {20, 4, 0, 0}));
  double t = 0;
  ASSERT_TRUE(RayHitsMesh(m, {0, 0, 50}, {0, 0, -1}, &t));
  EXPECT_NEAR(t, 48, 1e-12);
  EXPECT_FALSE(RayHitsMesh(m, {0, 5, 50}, {0, 0, -1}, &t));
  EXPECT_FALSE(RayHitsMesh(m, {0, 0, 50}, {0, 0, 1}, &t));  // behind the origin
  EXPECT_TRUE(ComponentMesh(ComponentKind::kGroundPlane, State({0, 0, 0}, {0, 0, 1}, {0, 0, 0, 0})).triangles.empty());
}

}  // namespace
}  // namespace cogform
