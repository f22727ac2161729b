#include "fabrication/turn_clearance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "fabrication/fab_check.h"
#include "support/shapes.h"

namespace cogform {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Eigen::Isometry3d TurnAbout(const Eigen::Vector3d& point, const Eigen::Vector3d& dir, double angle) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(angle, dir.normalized()).toRotationMatrix();
  T.translation() = point - T.linear() * point;
  return T;
}

double DistanceToLine(const Eigen::Vector3d& x, const Eigen::Vector3d& point, const Eigen::Vector3d& dir) {
  Eigen::Vector3d d = x - point, u = dir.normalized();
  return (d - d.dot(u) * u).norm();
}

// The smallest distance from the centre to a face's plane: the polyhedron holds the ball of it.
double InnerRadius(const Mesh& m, const Eigen::Vector3d& centre) {
  double r = 1e300;
  for (const auto& t : m.triangles) {
    Eigen::Vector3d a = m.vertices[t[0]], n = (m.vertices[t[1]] - a).cross(m.vertices[t[2]] - a).normalized();
    r = std::min(r, std::abs((a - centre).dot(n)));
  }
  return r;
}

// A torus round the z axis (major radius R, minor r, at height z), n by m quads.
Mesh Torus(double R, double r, double z, int n, int m) {
  Mesh out;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      double u = 2 * M_PI * i / n, v = 2 * M_PI * j / m;
      out.vertices.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), z + r * std::sin(v));
    }
  auto id = [&](int i, int j) { return ((i + n) % n) * m + (j + m) % m; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      out.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      out.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return out;
}

TEST(CommonTurnAxis, FindsTheAxisOfTurnsByAnyAngleAndRefusesOtherMotion) {
  Eigen::Vector3d point(3, -2, 5), dir = Eigen::Vector3d(1, 2, 2) / 3, centre(10, 0, 0);
  std::vector<Eigen::Isometry3d> poses = {Eigen::Isometry3d::Identity()};
  for (double angle : {0.3, 1.0, 2.0, 3.1, M_PI, -2.5}) poses.push_back(TurnAbout(point, dir, angle));
  auto axis = CommonTurnAxis(poses, centre, 20, 1e-6);
  ASSERT_TRUE(axis.has_value());
  EXPECT_NEAR(std::abs(axis->direction.dot(dir)), 1, 1e-12);
  EXPECT_LT(DistanceToLine(axis->point, point, dir), 1e-9);

  auto with = [&](const Eigen::Isometry3d& extra) {
    auto more = poses;
    more.push_back(extra);
    return CommonTurnAxis(more, centre, 20, 1e-6);
  };
  Eigen::Isometry3d slide = TurnAbout(point, dir, 0.7);
  slide.translation() += 0.01 * dir;
  EXPECT_FALSE(with(slide).has_value()) << "a screw is not a turn";
  EXPECT_FALSE(with(TurnAbout(point + 0.1 * dir.unitOrthogonal(), dir, 0.7)).has_value()) << "another axis";
  EXPECT_FALSE(with(TurnAbout(point, (dir + Eigen::Vector3d(0, 0, 0.01)).normalized(), 0.7)).has_value()) << "a tilted axis";
  EXPECT_FALSE(CommonTurnAxis({Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()}, centre, 20, 1e-6).has_value())
      << "no turn at all";
}

TEST(ClearanceOverATurn, TwoBallsAreApartByTheirCentresProfileDistanceLessTheirRadii) {
  // A ball of radius 2 turning round the z axis at radius 10, a still ball of radius 1: over the
  // whole turn they come |(10, 0) - (14, 0.5)| - 3 = 1.031 mm apart (their inscribed meshes a
  // little more).
  Eigen::Vector3d ca(10, 0, 0), cb(0, 14, 0.5);
  Mesh a = testing::MakeSphere(2, 5, ca), b = testing::MakeSphere(1, 5, cb);
  double d = std::hypot(14.0 - 10.0, 0.5);
  double at_least = d - 3, at_most = d - InnerRadius(a, ca) - InnerRadius(b, cb);
  TurnAxis z{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()};
  TurnClearance c = ClearanceOverATurn(a, b, z, 3.0, kNaN, 0.02, size_t{1} << 26);
  ASSERT_TRUE(c.complete);
  ASSERT_TRUE(c.within_reach);
  EXPECT_LE(c.lower_mm, at_most);
  EXPECT_GE(c.upper_mm, at_least);
  EXPECT_LE(c.upper_mm - c.lower_mm, 0.02 + 1e-12);
  EXPECT_GT(c.lower_mm, at_least - 0.02);
  EXPECT_NEAR((c.at - cb).norm(), 1, 0.01) << "a point of the still ball";
  Eigen::Vector2d towards = (Eigen::Vector2d(10, 0) - Eigen::Vector2d(14, 0.5)).normalized();
  Eigen::Vector2d at_profile(std::hypot(c.at.x(), c.at.y()), c.at.z());
  EXPECT_GT((at_profile - Eigen::Vector2d(14, 0.5)).normalized().dot(towards), 0.95) << "on the side the turn passes";

  // Asked only whether they clear a need, it answers as soon as it knows.
  TurnClearance clear = ClearanceOverATurn(a, b, z, 3.0, 0.5, 0.02, size_t{1} << 26);
  ASSERT_TRUE(clear.complete);
  EXPECT_GE(clear.lower_mm, 0.5);
  TurnClearance too_close = ClearanceOverATurn(a, b, z, 3.0, 1.2, 0.02, size_t{1} << 26);
  ASSERT_TRUE(too_close.complete);
  EXPECT_EQ(too_close.lower_mm, -std::numeric_limits<double>::infinity());
  EXPECT_LT(too_close.upper_mm, 1.2);
  EXPECT_GE(too_close.upper_mm, at_least);

  // Beyond reach: nothing within it.
  TurnClearance far = ClearanceOverATurn(a, b, z, 0.5, kNaN, 0.02, size_t{1} << 26);
  ASSERT_TRUE(far.complete);
  EXPECT_FALSE(far.within_reach);
  // Too much work for the cap: nothing is known.
  EXPECT_FALSE(ClearanceOverATurn(a, b, z, 3.0, kNaN, 0.02, 100).complete);
}

TEST(ClearanceOverATurn, ASurfaceOfRevolutionCostsOneRingOfItsTriangles) {
  // Two coaxial tori, 5 mm apart in height, minor radii 2 and 1.5: 1.5 mm apart at every angle.
  Mesh a = Torus(20, 2, 0, 360, 32), b = Torus(20, 1.5, 5, 360, 32);
  TurnAxis z{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()};
  TurnClearance c = ClearanceOverATurn(a, b, z, 2.0, kNaN, 0.05, size_t{1} << 26);
  ASSERT_TRUE(c.complete);
  ASSERT_TRUE(c.within_reach);
  EXPECT_LE(c.lower_mm, 1.5 + 1e-9);
  EXPECT_GE(c.upper_mm, 1.5 - 0.01);
  EXPECT_LE(c.upper_mm - c.lower_mm, 0.05 + 1e-12);  // the polygon's chords come a little nearer
  EXPECT_LT(c.samples, a.triangles.size() / 10) << "the 360 copies of each profile are covered once";
}

// The motion check takes a part that turns about one axis over every angle at once, and still
// names a pair that the turn brings too close.
TEST(FabCheck, APartTurningAboutOneAxisIsCheckedOverEveryAngle) {
  Fabrication f;
  f.d_gap = 0.4, f.voxel_mm = 0.1;
  PrintedPart body, wheel;
  body.name = "body", body.is_body = true, body.voxel_mm = 0.1;
  wheel.name = "wheel", wheel.voxel_mm = 0.1;
  wheel.mesh = testing::MakeSphere(2, 5, Eigen::Vector3d(10, 0, 0));
  MotionTrack still, turning;
  still.poses.assign(1, {});
  turning.poses.assign(1, {});
  for (int k = 0; k <= 360; ++k) {
    still.poses[0].push_back(Eigen::Isometry3d::Identity());
    turning.poses[0].push_back(TurnAbout(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 2 * M_PI * k / 360));
  }
  body.motion = body.check_motion = still;
  wheel.motion = wheel.check_motion = turning;
  // A block beside the wheel's path at 90 degrees, 0.6 mm clear of it.
  body.mesh = testing::MakeBox({-1, 12.6, -1}, {1, 14, 1});
  f.parts.push_back(std::move(body));
  f.parts.push_back(std::move(wheel));
  FabChecks c = CheckFabrication(f, FabOptions(), Progress());
  EXPECT_TRUE(c.is_ok()) << (c.failures.empty() ? "" : c.failures[0]);
  ASSERT_EQ(c.pairs.size(), 1u);
  EXPECT_EQ(c.pairs[0].run, PairReport::kEveryAngle);
  EXPECT_GE(c.pairs[0].worst_mm, c.pairs[0].required_mm);
  EXPECT_LE(c.pairs[0].worst_mm, 0.6);
  EXPECT_GE(c.pairs[0].worst_at_most_mm, 0.6 - 0.01);

  // 0.2 mm clear: the turn's bound falls short, the samples measure it and fail it.
  f.parts[0].mesh = testing::MakeBox({-1, 12.2, -1}, {1, 14, 1});
  FabChecks close = CheckFabrication(f, FabOptions(), Progress());
  ASSERT_FALSE(close.is_ok());
  EXPECT_NE(close.failures[0].find("parts 'body' and 'wheel' come 0.2"), std::string::npos) << close.failures[0];
}

}  // namespace
}  // namespace cogform
