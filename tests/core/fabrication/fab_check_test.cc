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

// A part cut in two is named with what a user needs to mend it: the loose piece's size and place,
// and the part next to it.
TEST(FabCheck, ALoosePieceIsNamedWithItsPlaceAndThePartBesideIt) {
  Fabrication f;
  f.d_gap = 0.4, f.voxel_mm = 0.1;
  PrintedPart body, axle;
  body.name = "body", body.is_body = true, body.voxel_mm = 0.1;
  axle.name = "axle", axle.voxel_mm = 0.1;
  body.mesh = testing::MakeBox({0, 0, 0}, {20, 20, 10});
  AppendMesh(testing::MakeBox({4, 4, 12}, {8, 6, 13}), &body.mesh);  // 8 mm^3, 2 mm above the rest
  axle.mesh = testing::MakeBox({4, 4, 14}, {6, 6, 30});              // 1 mm above the loose piece
  MotionTrack still;
  still.poses.assign(1, std::vector<Eigen::Isometry3d>(2, Eigen::Isometry3d::Identity()));
  body.motion = body.check_motion = axle.motion = axle.check_motion = still;
  f.parts.push_back(std::move(body));
  f.parts.push_back(std::move(axle));
  FabChecks c = CheckFabrication(f, FabOptions(), Progress());
  ASSERT_FALSE(c.is_ok());
  ASSERT_EQ(c.parts[0].pieces, 2);
  EXPECT_EQ(c.failures[0],
            "part 'body' is in 2 pieces: 8.0 mm^3 at (6.0, 5.0, 12.5) (4.0 x 2.0 x 1.0 mm) is cut loose from the rest, next to "
            "'axle' (1.0 mm away), whose room to move may be what cuts it off: move what cuts it off, or give the shape more "
            "material there");
}

}  // namespace
}  // namespace cogform
