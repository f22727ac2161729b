#include "geometry/exact_shape.h"

#include <gtest/gtest.h>

#include "support/shapes.h"

namespace cogform {
namespace {

TEST(ExactShape, ClosestPointAndSignOnABox) {
  auto shape = ExactShape::Build(testing::MakeBox({0, 0, 0}, {10, 20, 30}));
  ASSERT_TRUE(shape.ok());
  double d;
  Eigen::Vector3d c = (*shape)->ClosestPoint({5, 5, 40}, &d);
  EXPECT_NEAR(d, 10, 1e-5);
  EXPECT_NEAR(c.z(), 30, 1e-5);
  EXPECT_NEAR((*shape)->SignedDistance({5, 5, 5}), -5, 1e-5);
  EXPECT_NEAR((*shape)->SignedDistance({-3, 5, 5}), 3, 1e-5);
}

TEST(ExactShape, InsideVotesSurviveRaysThroughEdgesAndVertices) {
  // Points on the box's diagonals send some rays straight through edges and corners.
  auto shape = ExactShape::Build(testing::MakeBox({-1, -1, -1}, {1, 1, 1}));
  ASSERT_TRUE(shape.ok());
  EXPECT_TRUE((*shape)->IsInside({0, 0, 0}));
  EXPECT_TRUE((*shape)->IsInside({0.5, 0.5, 0.5}));
  EXPECT_FALSE((*shape)->IsInside({1.5, 1.5, 1.5}));
  EXPECT_FALSE((*shape)->IsInside({2, 0, 0}));
}

TEST(ExactShape, ClosestPointOnTriangleRegions) {
  Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_TRUE(ClosestPointOnTriangle({-1, -1, 0}, a, b, c).isApprox(a));
  EXPECT_TRUE(ClosestPointOnTriangle({0.2, 0.2, 3}, a, b, c).isApprox(Eigen::Vector3d(0.2, 0.2, 0)));
  EXPECT_TRUE(ClosestPointOnTriangle({1, 1, 0}, a, b, c).isApprox(Eigen::Vector3d(0.5, 0.5, 0)));
}

TEST(ExactShape, EmptyMeshIsAnError) {
  EXPECT_FALSE(ExactShape::Build(Mesh{}).ok());
}

}  // namespace
}  // namespace cogform
