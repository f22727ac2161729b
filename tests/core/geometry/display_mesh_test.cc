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

// A segmentation's face labels carry over to the light copy, and splitting it by label gives the
// body and the part without losing or repeating a face.
TEST(DisplayMesh, FaceLabelsFollowTheClusteringAndSplitTheMesh) {
  Mesh sphere = testing::MakeSphere(50, 5);
  std::vector<int> label;
  for (const auto& t : sphere.triangles) label.push_back(sphere.vertices[t[0]].z() > 20 ? 0 : -1);
  std::vector<int> source;
  Mesh light = ClusterVertices(sphere, 40, &source);
  ASSERT_EQ(source.size(), light.triangles.size());
  std::vector<int> light_label;
  for (size_t f = 0; f < light.triangles.size(); ++f) {
    ASSERT_GE(source[f], 0);
    ASSERT_LT(source[f], static_cast<int>(sphere.triangles.size()));
    light_label.push_back(label[source[f]]);
  }
  Mesh cap = FacesLabelled(light, light_label, 0), body = FacesLabelled(light, light_label, -1);
  EXPECT_EQ(cap.triangles.size() + body.triangles.size(), light.triangles.size());
  EXPECT_GT(cap.triangles.size(), 0u);
  EXPECT_LT(cap.vertices.size(), light.vertices.size());
  for (const auto& v : cap.vertices) EXPECT_GT(v.z(), 10);  // the cut is at z = 20, faces and cells are a few mm
  EXPECT_TRUE(FacesLabelled(light, light_label, 7).triangles.empty());
}

}  // namespace
}  // namespace cogform
