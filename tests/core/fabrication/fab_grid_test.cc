#include "fabrication/fab_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "fabrication/gear_profile.h"
#include "fabrication/primitive.h"
#include "support/polygon_distance.h"

namespace cogform {
namespace {

double ExactUnion(const std::vector<Primitive>& ps, const Eigen::Vector3d& p) {
  double d = 1e300;
  for (const auto& q : ps) d = std::min(d, q.Distance(p));
  return d;
}

// Compares the grid with the exact union on a lattice that is not the voxels': the sign away from
// the surface and the distance near it.
void ExpectTheExactUnion(const std::vector<Primitive>& ps, const FabGrid& grid, double from, double to) {
  FabGrid::Sampler s(grid);
  int wrong_sign = 0, samples = 0;
  double worst_band = 0;
  for (double x = from; x <= to; x += 0.37)
    for (double y = from; y <= to; y += 0.41)
      for (double z = from; z <= to; z += 0.43) {
        Eigen::Vector3d p(x, y, z);
        double exact = ExactUnion(ps, p), v = s(p);
        ++samples;
        if (std::abs(exact) > 0.3 && (exact < 0) != (v < 0)) ++wrong_sign;
        if (std::abs(exact) < 0.4) worst_band = std::max(worst_band, std::abs(exact - v));
      }
  EXPECT_EQ(wrong_sign, 0) << "of " << samples << " samples";
  EXPECT_LT(worst_band, 0.15);  // trilinear interpolation of exact voxel values, 0.25 mm voxels
}

TEST(FabGrid, AUnionOfManyPrimitivesHasTheSignsAndDistancesOfTheExactOne) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> at(-10, 10), size(0.5, 4);
  std::vector<Primitive> ps;
  for (int i = 0; i < 60; ++i) {
    Eigen::Vector3d c(at(rng), at(rng), at(rng)), a = Eigen::Vector3d(at(rng), at(rng), at(rng)).normalized();
    if (i % 3 == 0) ps.push_back(Primitive::Cylinder(c, a, size(rng), size(rng)));
    if (i % 3 == 1) ps.push_back(Primitive::Capsule(c, a, size(rng), size(rng)));
    if (i % 3 == 2)
      ps.push_back(Primitive::Box(c, Eigen::AngleAxisd(at(rng), a).toRotationMatrix(),
                                  Eigen::Vector3d(size(rng), size(rng), size(rng))));
  }
  auto grid = FabGrid::FromPrimitives(ps, 0.25, Progress(), "union");
  ASSERT_TRUE(grid.ok());
  ExpectTheExactUnion(ps, *grid, -16, 16);
}

TEST(FabGrid, WhereTwoSolidsOverlapDeeperThanTheBandTheUnionIsInside) {
  // Around x = 0 each box is 1 mm from its own face, less than a block's reach, but the union is
  // deep: whole leaves there hold only values clamped at the band, and must stay inside.
  std::vector<Primitive> ps = {
      Primitive::Box(Eigen::Vector3d(-4.5, 0, 0), Eigen::Matrix3d::Identity(), Eigen::Vector3d(5.5, 10, 10)),
      Primitive::Box(Eigen::Vector3d(4.5, 0, 0), Eigen::Matrix3d::Identity(), Eigen::Vector3d(5.5, 10, 10))};
  auto grid = FabGrid::FromPrimitives(ps, 0.25, Progress(), "union");
  ASSERT_TRUE(grid.ok());
  FabGrid::Sampler s(*grid);
  for (double x = -1; x <= 1; x += 0.125) EXPECT_LT(s(Eigen::Vector3d(x, 0.3, -0.2)), 0) << "at x = " << x;
  ExpectTheExactUnion(ps, *grid, -12, 12);
}

TEST(FabGrid, ASolidWhoseDistanceRoundsToTheBandsEdgeLeavesNoWrongSignedLeaf) {
  // A wheel's bore at 0.2 mm voxels: a voxel 3 voxels out rounded to the band's edge in float and
  // left a leaf with nothing written, which the clean-up took for deep inside.
  for (double grow : {0.1, 0.3, 0.5, 0.7}) {
    std::vector<Primitive> ps = {Primitive::Cylinder(Eigen::Vector3d(-61.00000841910162, -34.67113868375661, 19.999999999385),
                                                     Eigen::Vector3d(1.642688812309661e-08, 1, 0), 1.5, 9.43)};
    ps[0].grow = grow;
    auto grid = FabGrid::FromPrimitives(ps, 0.2, Progress(), "bore");
    ASSERT_TRUE(grid.ok());
    FabGrid::Sampler s(*grid);
    int wrong = 0;
    for (double x = -66; x < -56; x += 0.2)
      for (double y = -46; y < -23; y += 0.2)
        for (double z = 14; z < 26; z += 0.2) {
          Eigen::Vector3d p(x, y, z);
          double exact = ps[0].Distance(p);
          if (std::abs(exact) > 0.4 && (exact < 0) != (s(p) < 0)) ++wrong;
        }
    EXPECT_EQ(wrong, 0) << "grow " << grow;
  }
}

// The exact signed distance to a prism the slow way: to every edge of the outline, combined with
// the distance to the slab between its faces.
double BruteForcePrism(const Polygon2& outline, const Eigen::Isometry3d& frame, double z0, double z1,
                       const Eigen::Vector3d& world) {
  Eigen::Vector3d q = frame.inverse() * world;
  double across = testing::BruteForcePolygonDistance(outline, q.head<2>());
  double along = std::max(z0 - q.z(), q.z() - z1);
  if (across > 0 || along > 0) return std::hypot(std::max(across, 0.0), std::max(along, 0.0));
  return std::max(across, along);
}

TEST(FabGrid, APrismAlongAGridAxisHasItsExactDistancesAtTheVoxels) {
  // A 20-tooth gear turned about an axis along -y, off the lattice, against the brute-force
  // distance at every voxel centre of its box (the sampler returns a voxel's own value there).
  RackCutter cutter;
  cutter.module = 1;
  auto outline = GenerateSpurOutline(10, 20, cutter);
  ASSERT_TRUE(outline.ok()) << outline.error().message;
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  frame.linear() = (Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()))
                       .toRotationMatrix();
  frame.translation() = Eigen::Vector3d(1.234, -5.67, 0.891);
  const double h = 0.1, z0 = -2.05, z1 = 2.05;
  ASSERT_TRUE(FabGrid::PrismAlongGridAxis(*outline, frame, z0, z1));
  auto grid = FabGrid::FromPrism(*outline, frame, z0, z1, h);
  ASSERT_TRUE(grid.ok()) << grid.error().message;
  FabGrid::Sampler s(*grid);
  const double bw = FabGrid::kHalfWidthVoxels * h;
  int in_band = 0, wrong_sign = 0;
  double worst = 0;
  for (int i = -130; i <= 130; i += 2)
    for (int j = -90; j <= -25; j += 1)
      for (int k = -130; k <= 130; k += 7) {
        Eigen::Vector3d x(i * h, j * h, k * h);
        double exact = BruteForcePrism(*outline, frame, z0, z1, x), got = s(x);
        if (std::abs(exact) < bw - 1e-6) {
          ++in_band;
          worst = std::max(worst, std::abs(got - exact));
        } else if ((exact < 0) != (got < 0)) {
          ++wrong_sign;
        }
      }
  EXPECT_GT(in_band, 10000);
  EXPECT_LT(worst, 1e-5);
  EXPECT_EQ(wrong_sign, 0);
}

TEST(FabGrid, APrismOffTheGridAxesIsNotTakenForOne) {
  Polygon2 square = {{-5, -5}, {5, -5}, {5, 5}, {-5, 5}};
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  frame.linear() = Eigen::AngleAxisd(1e-9, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_TRUE(FabGrid::PrismAlongGridAxis(square, frame, -1, 1));  // 1e-8 mm off at most
  frame.linear() = Eigen::AngleAxisd(1e-5, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_FALSE(FabGrid::PrismAlongGridAxis(square, frame, -1, 1));
  EXPECT_FALSE(FabGrid::FromPrism(square, frame, -1, 1, 0.25).ok());
}

TEST(FabGrid, CancellingTheUnionStopsIt) {
  std::vector<Primitive> ps(50, Primitive::Cylinder(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 20, 20));
  Progress cancelled([](const std::string&, double) { return false; });
  auto grid = FabGrid::FromPrimitives(ps, 0.25, cancelled, "union");
  ASSERT_FALSE(grid.ok());
  EXPECT_TRUE(Progress::Cancelled(grid.error())) << grid.error().message;
}

}  // namespace
}  // namespace cogform
