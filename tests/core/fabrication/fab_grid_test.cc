#include "fabrication/fab_grid.h"

#include <gtest/gtest.h>

#include <random>

#include "fabrication/primitive.h"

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

TEST(FabGrid, CancellingTheUnionStopsIt) {
  std::vector<Primitive> ps(50, Primitive::Cylinder(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 20, 20));
  Progress cancelled([](const std::string&, double) { return false; });
  auto grid = FabGrid::FromPrimitives(ps, 0.25, cancelled, "union");
  ASSERT_FALSE(grid.ok());
  EXPECT_TRUE(Progress::Cancelled(grid.error())) << grid.error().message;
}

}  // namespace
}  // namespace cogform
