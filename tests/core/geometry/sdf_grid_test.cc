#include "geometry/sdf_grid.h"

#include <gtest/gtest.h>

#include "support/shapes.h"

namespace cogform {
namespace {

TEST(SdfGrid, SphereDistancesAreTrueDeepInside) {
  // A narrow band would clamp the centre to a few voxels; we need the true -50 mm there.
  auto grid = SdfGrid::Build(testing::MakeSphere(50, 5), {1.0, 256, 10});
  ASSERT_TRUE(grid.ok()) << grid.error().message;
  for (double r : {0.0, 10.0, 25.0, 45.0, 49.0, 55.0}) {
    double p[3] = {r * 0.6, r * 0.8, 0};
    EXPECT_NEAR(grid->Distance(p), r - 50, 0.6) << "at radius " << r;
  }
}

TEST(SdfGrid, GradientOfTheInterpolantPointsOutwards) {
  auto grid = SdfGrid::Build(testing::MakeBox({-20, -20, -20}, {20, 20, 20}), {0.5, 256, 10});
  ASSERT_TRUE(grid.ok());
  using Jet = ceres::Jet<double, 3>;
  Jet p[3] = {Jet(15.2, 0), Jet(0.3, 1), Jet(-1.1, 2)};
  Jet d = grid->Distance(p);
  EXPECT_NEAR(d.a, -4.8, 1e-3);
  EXPECT_NEAR(d.v[0], 1, 1e-3);
  EXPECT_NEAR(d.v[1], 0, 1e-3);
}

TEST(SdfGrid, RefusesAnOpenMesh) {
  Mesh m = testing::MakeBox({0, 0, 0}, {10, 10, 10});
  m.triangles.pop_back();
  auto grid = SdfGrid::Build(m);
  ASSERT_FALSE(grid.ok());
  EXPECT_NE(grid.error().message.find("open"), std::string::npos);
}

}  // namespace
}  // namespace cogform
