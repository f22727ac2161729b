#include "geometry/display_mesh.h"

#include <gtest/gtest.h>

#include "geometry/mesh_check.h"
#include "support/shapes.h"

namespace cogform {
namespace {

TEST(DisplayMesh, ClusteringKeepsTheShapeWithFewerFaces) {
  Mesh sphere = testing::MakeSphere(50, 6);  // 32768 faces
  Mesh light = ClusterVertices(sphere, 40);   // cells of 2.5 mm
  EXPECT_LT(light.triangles.size(), sphere.triangles.size() / 2);
  EXPECT_GT(light.triangles.size(), 1000u);
  Box3 a = BoundingBox(sphere), b = BoundingBox(light);
  EXPECT_LT((a.min - b.min).norm(), 2.5 * std::sqrt(3.0));
  EXPECT_LT((a.max - b.max).norm(), 2.5 * std::sqrt(3.0));
  EXPECT_NEAR(SignedVolume(light), SignedVolume(sphere), 0.05 * SignedVolume(sphere));
  for (const auto& t : light.triangles) {
    EXPECT_NE(t[0], t[1]);
    EXPECT_NE(t[1], t[2]);
    EXPECT_NE(t[0], t[2]);
  }
}

TEST(DisplayMesh, ACoarseGridCannotAddFaces) {
  Mesh box = testing::MakeBox({0, 0, 0}, {10, 20, 30});
  Mesh same = ClusterVertices(box, 1000);
  EXPECT_EQ(same.triangles.size(), box.triangles.size());
  EXPECT_LE(ClusterVertices(box, 1).triangles.size(), box.triangles.size());
}

}  // namespace
}  // namespace cogform
