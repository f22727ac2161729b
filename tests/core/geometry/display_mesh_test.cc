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

// Each level is the clustering at its grid (or the mesh itself), split into body and parts the
// same way at every level.
TEST(DisplayMesh, LevelsAreTheClusteringsSplitByPart) {
  Mesh sphere = testing::MakeSphere(50, 5);
  std::vector<int> label;
  for (const auto& t : sphere.triangles) label.push_back(sphere.vertices[t[0]].z() > 20 ? 0 : -1);
  std::vector<DisplayLevel> levels = DisplayLevels(sphere, label, 1, {20, 40, 0});
  ASSERT_EQ(levels.size(), 3u);
  EXPECT_EQ(levels[2].body.triangles.size() + levels[2].parts[0].triangles.size(), sphere.triangles.size());
  for (size_t i = 0; i < 2; ++i) {
    ASSERT_EQ(levels[i].parts.size(), 1u);
    EXPECT_EQ(levels[i].body.triangles.size() + levels[i].parts[0].triangles.size(),
              ClusterVertices(sphere, levels[i].cells_per_side).triangles.size());
    EXPECT_GT(levels[i].parts[0].triangles.size(), 0u);
    for (const auto& v : levels[i].parts[0].vertices) EXPECT_GT(v.z(), 10);
  }
  EXPECT_LT(levels[0].body.triangles.size(), levels[1].body.triangles.size());
  // Without labels everything is body, and the parts asked for are there, empty.
  std::vector<DisplayLevel> plain = DisplayLevels(sphere, {}, 0, {40});
  EXPECT_EQ(plain[0].body.triangles.size(), ClusterVertices(sphere, 40).triangles.size());
  EXPECT_TRUE(plain[0].parts.empty());
}

// The coarsest level whose cell is small enough on screen, else the finest; the mesh itself is
// the finest of all.
TEST(DisplayMesh, TheLevelShownIsTheCoarsestWhoseCellsAreSmallOnScreen) {
  std::vector<DisplayLevel> levels(3);
  levels[0].cells_per_side = 90, levels[1].cells_per_side = 180, levels[2].cells_per_side = 0;
  // A 200 mm shape: cells of 2.22 and 1.11 mm.
  EXPECT_EQ(ChooseDisplayLevel(levels, 200, 2.7, 8), 0u);   // 6.0 px
  EXPECT_EQ(ChooseDisplayLevel(levels, 200, 4.0, 8), 1u);   // 8.9 and 4.4 px
  EXPECT_EQ(ChooseDisplayLevel(levels, 200, 10.0, 8), 2u);  // 22 and 11 px: the mesh itself
  std::vector<DisplayLevel> no_mesh(levels.begin(), levels.begin() + 2);
  EXPECT_EQ(ChooseDisplayLevel(no_mesh, 200, 10.0, 8), 1u);  // none small enough: the finest
  std::swap(no_mesh[0], no_mesh[1]);
  EXPECT_EQ(ChooseDisplayLevel(no_mesh, 200, 2.7, 8), 1u);  // by cells, not by position
}

}  // namespace
}  // namespace cogform
