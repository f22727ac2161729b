#include "geometry/mesh.h"

#include <gtest/gtest.h>

#include <cmath>

namespace cogform {
namespace {

TEST(MeshTest, TransformedBoxHoldsEveryCornerOfTheMovedBox) {
  Box3 box;
  box.Extend({-1, -2, -3});
  box.Extend({1, 2, 3});
  Eigen::Isometry3d pose = Eigen::Translation3d(10, 0, 0) * Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ());
  Box3 moved = TransformedBox(box, pose, 0.5);
  // The 45-degree turn about z makes the x and y extents (1 + 2) / sqrt(2) each way.
  double half = 3 / std::sqrt(2.0);
  EXPECT_NEAR(moved.min.x(), 10 - half - 0.5, 1e-12);
  EXPECT_NEAR(moved.max.x(), 10 + half + 0.5, 1e-12);
  EXPECT_NEAR(moved.min.y(), -half - 0.5, 1e-12);
  EXPECT_NEAR(moved.max.z(), 3.5, 1e-12);
}

TEST(MeshTest, RayCrossesTriangleOnlyAheadOfItsOriginAndInsideTheTriangle) {
  Eigen::Vector3d a(0, 0, 1), b(2, 0, 1), c(0, 2, 1);
  double t = 0;
  ASSERT_TRUE(RayCrossesTriangle({0.5, 0.5, 0}, {0, 0, 2}, a, b, c, &t));
  EXPECT_NEAR(t, 0.5, 1e-12);  // direction is not unit: t is in its lengths
  EXPECT_FALSE(RayCrossesTriangle({0.5, 0.5, 2}, {0, 0, 1}, a, b, c, &t));   // behind
  EXPECT_FALSE(RayCrossesTriangle({1.5, 1.5, 0}, {0, 0, 1}, a, b, c, &t));   // beside
  EXPECT_FALSE(RayCrossesTriangle({0.5, 0.5, 0}, {1, 0, 0}, a, b, c, &t));   // parallel
}

}  // namespace
}  // namespace cogform
