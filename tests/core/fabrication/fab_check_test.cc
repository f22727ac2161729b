#include "fabrication/fab_check.h"

#include <gtest/gtest.h>

#include "fabrication/polygon2d.h"
#include "support/shapes.h"

namespace cogform {
namespace {

Mesh Flipped(Mesh m) {
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  return m;
}

TEST(MeshTopology, AHollowShellIsOnePieceAndTwoLooseBoxesAreTwo) {
  Mesh shell = testing::MakeBox({0, 0, 0}, {10, 10, 10});
  AppendMesh(Flipped(testing::MakeBox({1, 1, 1}, {9, 9, 9})), &shell);
  EXPECT_EQ(SplitSurfaces(shell).size(), 2u);
  EXPECT_EQ(CountPieces(shell), 1);
  auto pieces = SplitPieces(shell);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_NEAR(SignedVolume(pieces[0]), 1000 - 512, 1e-9);
  Mesh two = testing::MakeBox({0, 0, 0}, {1, 1, 1});
  AppendMesh(testing::MakeBox({3, 0, 0}, {4, 1, 1}), &two);
  EXPECT_EQ(CountPieces(two), 2);
}

TEST(MeshTopology, CrossingBoxesIntersectAndTouchingOnesDoNot) {
  Mesh crossing = testing::MakeBox({0, 0, 0}, {2, 2, 2});
  AppendMesh(testing::MakeBox({1, 1, 1}, {3, 3, 3}), &crossing);
  Eigen::Vector3d at;
  EXPECT_GT(CountSelfIntersections(crossing, &at), 0);
  Mesh apart = testing::MakeBox({0, 0, 0}, {2, 2, 2});
  AppendMesh(testing::MakeBox({2.5, 0, 0}, {4, 2, 2}), &apart);
  EXPECT_EQ(CountSelfIntersections(apart, nullptr), 0);
  EXPECT_EQ(CountSelfIntersections(testing::MakeSphere(5, 4), nullptr), 0);
}

TEST(MeshTopology, TriangleTests) {
  Eigen::Vector3d a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  EXPECT_TRUE(TrianglesIntersect(a, b, c, {0.5, 0.5, -1}, {0.5, 0.5, 1}, {1.5, 0.2, 1}));
  EXPECT_FALSE(TrianglesIntersect(a, b, c, {0.5, 0.5, 0.1}, {0.5, 0.5, 1}, {1.5, 0.2, 1}));
  // Coplanar and overlapping.
  EXPECT_TRUE(TrianglesIntersect(a, b, c, {0.2, 0.2, 0}, {3, 0.2, 0}, {0.2, 3, 0}));
  EXPECT_FALSE(TrianglesIntersect(a, b, c, {3, 3, 0}, {5, 3, 0}, {3, 5, 0}));
}

TEST(MeshDistance, SignsByPseudonormalsInsideAndOutside) {
  MeshDistance box(testing::MakeBox({0, 0, 0}, {10, 10, 10}));
  EXPECT_NEAR(box.Signed({5, 5, 5}, 100), -5, 1e-9);
  EXPECT_NEAR(box.Signed({12, 5, 5}, 100), 2, 1e-9);
  EXPECT_NEAR(box.Signed({11, 11, 5}, 100), std::sqrt(2.0), 1e-9);  // nearest an edge
  EXPECT_NEAR(box.Signed({11, 11, 11}, 100), std::sqrt(3.0), 1e-9);  // nearest a corner
  EXPECT_NEAR(box.Signed({9.9, 9.9, 9.9}, 100), -0.1, 1e-9);
  EXPECT_EQ(box.Signed({50, 5, 5}, 3), 3);  // beyond the limit
  EXPECT_NEAR(box.Ray({5, 5, -5}, {0, 0, 1}), 5, 1e-5);
}

}  // namespace
}  // namespace cogform
