#include "fabrication/swept_cutaway.h"

#include <gtest/gtest.h>

namespace cogform {
namespace {

// FABRICATION.md 5.11: an eccentric disc (radius 10, 4 thick, its centre 3 mm off the axis it
// turns about) sweeps exactly the cylinder of radius 13.
struct EccentricDisc {
  double R = 10, e = 3, half = 2, h = 0.25;
  Primitive disc = Primitive::Cylinder(Eigen::Vector3d(e, 0, 0), Eigen::Vector3d::UnitZ(), R, half);
  Primitive exact = Primitive::Cylinder(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), R + e, half);
  MotionTrack Turn(int samples) const {
    MotionTrack t;
    t.poses.emplace_back();
    for (int k = 0; k <= samples; ++k)
      t.poses[0].push_back(Eigen::Isometry3d(Eigen::AngleAxisd(2 * M_PI * k / samples, Eigen::Vector3d::UnitZ())));
    return t;
  }
  // The worst under-cut (method inside the exact surface: > 0) and over-cut (< 0) near the surface.
  void Errors(const FabGrid& grid, double* under, double* over) const {
    FabGrid::Sampler s(grid);
    *under = -1e9, *over = 1e9;
    for (int k = 0; k < 720; ++k)
      for (double z : {-1.0, 0.0, 1.5})
        for (double dr : {-0.2, 0.0, 0.2}) {
          double a = 2 * M_PI * (k + 0.37) / 720;
          Eigen::Vector3d p((R + e + dr) * std::cos(a), (R + e + dr) * std::sin(a), z);
          double err = s(p) - exact.Distance(p);
          *under = std::max(*under, err), *over = std::min(*over, err);
        }
  }
};

TEST(SweptCutaway, SampledWithTheChordBoundIsNeverUnderCut) {
  EccentricDisc d;
  double tol = 0.05;
  SweepPlan plan = PlanSweep(d.Turn(36), ShapeOf({d.disc}), tol);
  EXPECT_LE(plan.max_grow, tol + 1e-9);
  EXPECT_GT(plan.poses.size(), 36u);  // refined between the 36 poses it was given
  auto grid = SweepPrimitives({d.disc}, plan, 0, d.h, Progress(), "sweep");
  ASSERT_TRUE(grid.ok());
  double under, over;
  d.Errors(*grid, &under, &over);
  EXPECT_LE(under, 0.01) << "the sweep misses part of the disc's path";
  EXPECT_GE(over, -(plan.max_grow + 0.5 * d.h)) << "over-cut by more than the chord bound and half a voxel";
}

TEST(SweptCutaway, EightPosesWithoutGrowthAreUnderCut) {
  // The check above must be able to fail: eight bare poses leave scallops.
  EccentricDisc d;
  SweepPlan plan;
  for (int k = 0; k < 8; ++k)
    plan.poses.push_back({Eigen::Isometry3d(Eigen::AngleAxisd(2 * M_PI * k / 8, Eigen::Vector3d::UnitZ())), 0});
  auto grid = SweepPrimitives({d.disc}, plan, 0, d.h, Progress(), "sweep");
  ASSERT_TRUE(grid.ok());
  double under, over;
  d.Errors(*grid, &under, &over);
  EXPECT_GT(under, 0.1);
}

TEST(SweptCutaway, AStillOrSpinningRoundPartNeedsOnePose) {
  EccentricDisc d;
  Primitive centred = Primitive::Cylinder(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 5, 1);
  SweepPlan spin = PlanSweep(d.Turn(360), ShapeOf({centred}), 0.05);
  EXPECT_EQ(spin.poses.size(), 1u);
  EXPECT_EQ(spin.source_poses, 361u);
}

TEST(SweptCutaway, ScrewPosesFollowARotationAboutAnOffsetAxis) {
  Eigen::Isometry3d a = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d b = Eigen::Translation3d(5, 0, 0) * Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()) *
                        Eigen::Translation3d(-5, 0, 0);
  Eigen::Isometry3d half = ScrewBetween(a, b, 0.5);
  Eigen::Isometry3d expect = Eigen::Translation3d(5, 0, 0) * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()) *
                             Eigen::Translation3d(-5, 0, 0);
  EXPECT_LT((half.matrix() - expect.matrix()).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace cogform
