#include "fabrication/surface_mask.h"

#include <gtest/gtest.h>

#include <random>

#include "fabrication/fab_check.h"
#include "support/shapes.h"

namespace cogform {
namespace {

// The mask may only skip a query whose answer is "at least a cell away": every point it calls
// far must be at least a cell from the surface, measured exactly.
void ExpectNeverSkipsANearPoint(const Mesh& mesh, double cell, const Box3& around, int samples) {
  SurfaceMask mask(mesh, cell);
  MeshDistance exact(mesh);
  std::mt19937 rng(7);
  int far = 0, near = 0;
  for (int i = 0; i < samples; ++i) {
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k) p[k] = std::uniform_real_distribution<double>(around.min[k], around.max[k])(rng);
    double d = std::abs(exact.Signed(p, 1e9));
    if (mask.Near(p)) {
      ++near;
    } else {
      ++far;
      EXPECT_GE(d, cell) << "at (" << p.transpose() << ")";
    }
  }
  // Most of the samples are far from the surface: the mask must tell them, or it saves nothing.
  EXPECT_GT(far, samples / 4);
  EXPECT_GT(near, 0);
}

TEST(SurfaceMask, APointItCallsFarIsAtLeastACellFromASphere) {
  Mesh ball = testing::MakeSphere(10, 3);
  ExpectNeverSkipsANearPoint(ball, 0.8, Box3{Eigen::Vector3d::Constant(-20), Eigen::Vector3d::Constant(20)}, 20000);
}

TEST(SurfaceMask, LargeTrianglesAreMarkedAllOverNotOnlyAtTheirCorners) {
  // A box of twelve triangles 40 mm across: a point 0.5 mm above the middle of a face is near.
  Mesh box = testing::MakeBox({0, 0, 0}, {40, 40, 40});
  SurfaceMask mask(box, 0.8);
  EXPECT_TRUE(mask.Near({20, 20, 40.5}));
  EXPECT_TRUE(mask.Near({13, 27, 39.5}));
  EXPECT_FALSE(mask.Near({20, 20, 20}));   // the middle, 20 mm from every face
  EXPECT_FALSE(mask.Near({20, 20, 45}));   // 5 mm above
  EXPECT_FALSE(mask.Near({-100, 0, 0}));   // far outside the grid
  ExpectNeverSkipsANearPoint(box, 0.8, Box3{Eigen::Vector3d::Constant(-3), Eigen::Vector3d::Constant(43)}, 20000);
}

TEST(SurfaceMask, AnEmptyMeshIsNearNothing) {
  SurfaceMask mask(Mesh(), 1.0);
  EXPECT_FALSE(mask.Near({0, 0, 0}));
}

}  // namespace
}  // namespace cogform
