#include "geometry/sdf_grid.h"

#include <gtest/gtest.h>

#include <random>

#include "geometry/background_shape_field.h"
#include "geometry/exact_shape.h"
#include "geometry/shape_edit.h"
#include "io/mesh_io.h"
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

// A shape far longer than it is thick (a row of a thousand gears) keeps its thin side resolved:
// at the longest side's 64 voxels this bar would be under two voxels thick, and its field there
// a blur; with 8 voxels across it holds the true distances, within a budget of 64^3 voxels.
TEST(SdfGrid, AShapeFarLongerThanItIsThickGetsVoxelsAcrossItsThinSide) {
  SdfGridOptions o;
  o.max_voxels_per_side = 64;
  o.min_voxels_across = 8;
  o.exterior_margin_mm = 4;
  Mesh bar = testing::MakeBox({0, -5, -5}, {400, 5, 5});
  const double voxel = DefaultVoxelSize(BoundingBox(bar), o);
  EXPECT_NEAR(voxel, 10.0 / 8, 1e-12);  // the thin side's, not 400 / 64
  auto grid = SdfGrid::Build(bar, o);
  ASSERT_TRUE(grid.ok()) << grid.error().message;
  EXPECT_DOUBLE_EQ(grid->voxel_size(), voxel);
  EXPECT_LE(static_cast<double>(grid->dims()[0]) * grid->dims()[1] * grid->dims()[2], 1.1 * 64 * 64 * 64);
  for (double x : {37.0, 200.0, 391.0})
    for (double y : {0.0, 2.0, -3.5}) {
      double p[3] = {x, y, 0};
      EXPECT_NEAR(grid->Distance(p), std::abs(y) - 5, 0.5 * voxel) << "at x " << x << ", y " << y;
    }
  // Thinner still, the budget wins: never more voxels than a cube of 64 a side holds.
  Mesh needle = testing::MakeBox({0, -0.1, -0.1}, {400, 0.1, 0.1});
  const double coarse = DefaultVoxelSize(BoundingBox(needle), o);
  EXPECT_GT(coarse, 0.2 / 8);
  EXPECT_NEAR(400 * 0.2 * 0.2 / std::pow(coarse, 3), 64.0 * 64 * 64, 1.0);
  // A shape as thick as it is long keeps the longest side's rule.
  EXPECT_DOUBLE_EQ(DefaultVoxelSize(BoundingBox(testing::MakeBox({0, 0, 0}, {64, 40, 30})), o), 1.0);
  EXPECT_EQ(DefaultVoxelSize(BoundingBox(testing::MakeBox({0, 0, 0}, {64, 40, 0})), o), 0.0);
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

Mesh ProjectCar() {
  auto read = ReadMesh(std::string(COGFORM_SOURCE_DIR) + "/assets/car.obj");
  EXPECT_TRUE(read.ok()) << read.error().message;
  return read.ok() ? *read : Mesh{};
}

SdfGridOptions WithVoxels(int along_longest_side) {
  SdfGridOptions o;
  o.max_voxels_per_side = along_longest_side;
  return o;
}

// The warped field of an edited shape, against the edited mesh's own field built at the same
// voxel: never the other sign away from the surface, never more room than there is (up to the
// two fields' interpolation, a voxel), and inside, the exact search's start bounds Embree's distance.
TEST(SdfGrid, AWarpedFieldNeverClaimsMoreRoomThanTheEditedShapeHas) {
  Mesh car = ProjectCar();
  ASSERT_FALSE(car.triangles.empty());
  SdfGridOptions o;
  o.voxel_size_mm = 1.5;
  auto grid = SdfGrid::Build(car, o);
  ASSERT_TRUE(grid.ok()) << grid.error().message;
  ShapeEdit e;
  e.scale = {1.25, 0.85, 1.1};
  e.slabs.push_back({0, 0.2 * BoundingBox(car).max.x(), 15});
  auto maps = ShapeEditMaps(BoundingBox(car), e);
  ASSERT_TRUE(maps.ok()) << maps.error().message;
  EXPECT_FALSE(SdfGrid::WarpIsExact(*maps));
  Mesh edited = MapMesh(car, *maps);
  SdfGrid warped = grid->Warped(*maps);
  EXPECT_TRUE(warped.is_warped());
  auto own = SdfGrid::Build(edited, o);
  ASSERT_TRUE(own.ok());
  auto exact = ExactShape::Build(edited);
  ASSERT_TRUE(exact.ok());
  Box3 box = BoundingBox(edited);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> unit(0, 1);
  const double voxel = o.voxel_size_mm * maps->at(0).max_slope();
  int inside = 0;
  double worst_excess = -1e9, closest_to_truth = 1e9;
  for (int k = 0; k < 3000; ++k) {
    Eigen::Vector3d p;
    for (int a = 0; a < 3; ++a) p[a] = box.min[a] - 5 + unit(random) * (box.size()[a] + 10);
    const double truth = own->Distance(p.data()), bound = warped.Distance(p.data());
    if (std::abs(truth) > 2 * voxel) EXPECT_EQ(truth < 0, bound < 0) << p.transpose() << " " << truth << " " << bound;
    worst_excess = std::max(worst_excess, std::abs(bound) - std::abs(truth));
    if (truth < 0) inside++, closest_to_truth = std::min(closest_to_truth, std::abs(bound - truth));
    if (truth < 0) EXPECT_GE(warped.DistanceBound(p.data()), std::abs((*exact)->SignedDistance(p))) << p.transpose();
  }
  EXPECT_GT(inside, 300);
  EXPECT_LE(worst_excess, voxel);
  EXPECT_LT(closest_to_truth, 0.1 * voxel);  // a bound, not a constant
}

TEST(SdfGrid, AUniformScaleWarpIsTheScaledShapesOwnField) {
  const Mesh car = ProjectCar();
  SdfGridOptions o = WithVoxels(64);
  // True distances out to the farthest point compared (19 mm outside the scaled car): beyond its
  // exterior band (in mm, so not scaled with the shape) a field holds only a bound.
  o.exterior_margin_mm = 30;
  auto grid = SdfGrid::Build(car, o);
  ASSERT_TRUE(grid.ok());
  ShapeEdit e;
  e.scale = {1.3, 1.3, 1.3};
  auto maps = ShapeEditMaps(BoundingBox(car), e);
  ASSERT_TRUE(maps.ok());
  EXPECT_TRUE(SdfGrid::WarpIsExact(*maps));
  Mesh edited = MapMesh(car, *maps);
  auto rebuilt = SdfGrid::Build(edited, o);
  ASSERT_TRUE(rebuilt.ok());
  SdfGrid warped = grid->Warped(*maps);
  Box3 box = BoundingBox(edited);
  for (double t = 0.05; t < 1; t += 0.05) {
    Eigen::Vector3d p = box.min + t * box.size();
    p.y() = 0;  // through the middle, where the car is
    EXPECT_NEAR(warped.Distance(p.data()), rebuilt->Distance(p.data()), 1e-3 * box.size().maxCoeff()) << t;
  }
  // No edit at all is the field itself, unwarped.
  EXPECT_FALSE(grid->Warped({AxisMap(), AxisMap(), AxisMap()}).is_warped());
}

TEST(SdfGrid, ABuildOnItsOwnThreadGivesTheSameFieldAndTreeOrStopsWhenCancelled) {
  const Mesh car = ProjectCar();
  auto direct = SdfGrid::Build(car, WithVoxels(64));
  ASSERT_TRUE(direct.ok());
  BackgroundShapeField side(car, WithVoxels(64));
  auto taken = side.Take();
  ASSERT_TRUE(taken.ok()) << taken.error().message;
  EXPECT_TRUE(side.ready());
  EXPECT_EQ(taken->grid.ToBytes(), direct->ToBytes());
  // Its Embree tree answers as one built here.
  auto exact = ExactShape::Build(car);
  ASSERT_TRUE(exact.ok() && taken->exact);
  const Box3 box = BoundingBox(car);
  for (double t = 0.05; t < 1; t += 0.1) {
    const Eigen::Vector3d p = box.min + t * box.size();
    EXPECT_EQ(taken->exact->SignedDistance(p), (*exact)->SignedDistance(p)) << t;
  }
  EXPECT_FALSE(side.Take().ok());  // once only

  BackgroundShapeField stopped(car, WithVoxels(384));  // long enough to be stopped on the way
  stopped.Cancel();
  auto none = stopped.Take();
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().message, kCancelledBuild);
}

}  // namespace
}  // namespace cogform
