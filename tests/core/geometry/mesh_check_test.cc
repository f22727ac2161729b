#include "geometry/mesh_check.h"

#include <gtest/gtest.h>

#include "support/shapes.h"

namespace cogform {
namespace {

TEST(MeshCheck, ClosedBoxIsAValidSolid) {
  MeshCheck c = CheckMesh(testing::MakeBox({0, 0, 0}, {1, 2, 3}));
  EXPECT_TRUE(c.is_valid_solid()) << c.Describe();
  EXPECT_NEAR(c.signed_volume, 6, 1e-12);
}

TEST(MeshCheck, HoleIsReportedInPlainWords) {
  Mesh m = testing::MakeBox({0, 0, 0}, {1, 1, 1});
  m.triangles.pop_back();
  MeshCheck c = CheckMesh(m);
  EXPECT_FALSE(c.is_closed());
  EXPECT_EQ(c.boundary_edges, 3);
  EXPECT_NE(c.Describe().find("open"), std::string::npos);
}

TEST(MeshCheck, FlippedFaceAndInsideOut) {
  Mesh m = testing::MakeBox({0, 0, 0}, {1, 1, 1});
  std::swap(m.triangles[0][1], m.triangles[0][2]);
  EXPECT_GT(CheckMesh(m).misoriented_edges, 0);
  Mesh inverted = testing::MakeBox({0, 0, 0}, {1, 1, 1});
  for (auto& t : inverted.triangles) std::swap(t[1], t[2]);
  MeshCheck c = CheckMesh(inverted);
  EXPECT_LT(c.signed_volume, 0);
  EXPECT_NE(c.Describe().find("inside out"), std::string::npos);
  EXPECT_EQ(RepairMesh(&inverted), "flipped an inside-out mesh");
  EXPECT_TRUE(CheckMesh(inverted).is_valid_solid());
}

TEST(MeshCheck, EdgesOfThreeFacesAreNonManifoldAndCollapsedFacesHaveNone) {
  // Two boxes glued along one edge: four faces at that edge.
  Mesh m = testing::MakeBox({0, 0, 0}, {1, 1, 1});
  Mesh other = testing::MakeBox({1, 1, 0}, {2, 2, 1});
  int base = static_cast<int>(m.vertices.size());
  for (const auto& v : other.vertices) m.vertices.push_back(v);
  for (const auto& t : other.triangles) m.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  Mesh glued = m;
  for (auto& t : glued.triangles)
    for (int& k : t)
      for (int v = 0; v < base; ++v)
        if (k >= base && glued.vertices[k] == glued.vertices[v]) k = v;
  MeshCheck c = CheckMesh(glued);
  EXPECT_EQ(c.non_manifold_edges, 1) << c.Describe();
  EXPECT_EQ(c.boundary_edges, 0);
  EXPECT_FALSE(c.is_closed());
  // A collapsed triangle (a repeated index) counts as degenerate and adds no edge uses.
  Mesh box = testing::MakeBox({0, 0, 0}, {1, 1, 1});
  box.triangles.push_back({0, 0, 1});
  MeshCheck d = CheckMesh(box);
  EXPECT_EQ(d.degenerate_triangles, 1);
  EXPECT_TRUE(d.is_closed()) << d.Describe();
  EXPECT_EQ(d.misoriented_edges, 0);
}

TEST(MeshCheck, RepairWeldsDuplicatesAndDropsCollapsedTriangles) {
  Mesh m = testing::MakeBox({0, 0, 0}, {1, 1, 1});
  m.vertices.push_back(m.vertices[0]);  // a duplicate of vertex 0 used by one triangle
  m.triangles[0][0] = 8;
  m.triangles.push_back({1, 1, 2});  // collapsed
  EXPECT_FALSE(CheckMesh(m).is_closed());
  std::string done = RepairMesh(&m);
  EXPECT_NE(done.find("dropped 1 collapsed"), std::string::npos);
  EXPECT_TRUE(CheckMesh(m).is_valid_solid()) << CheckMesh(m).Describe();
}

}  // namespace
}  // namespace cogform
