#include "fabrication/fixation.h"

#include <gtest/gtest.h>

#include "support/shapes.h"

namespace cogform {
namespace {

// FABRICATION.md 5.11: an axle inside a box-shaped shell; the strut goes to the nearest wall that
// is not blocked.
struct BoxScene {
  std::unique_ptr<ExactShape> shape;
  StrutSearch search;
  Eigen::Vector3d anchor = Eigen::Vector3d(0, 0, 8);  // 8 mm above the floor, 20 from the other walls
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();
  BoxScene() {
    shape = std::move(*ExactShape::Build(testing::MakeBox({-20, -20, 0}, {20, 20, 40})));
    search.shape = shape.get();
    search.shell_mm = 1.2;
    search.width_mm = 3;
    search.max_length_mm = 40;
  }
  void Block(const std::string& owner, const Primitive& p) {
    search.obstacles.push_back({owner, [p](const Eigen::Vector3d& x) { return p.Distance(x); }, Box3()});
  }
};

TEST(Fixation, TheStrutGoesToTheNearestWall) {
  BoxScene s;
  auto strut = FindStrut(s.search, "axle", s.anchor, StrutDirections(*s.shape, s.anchor, &s.axis), 1.6);
  ASSERT_TRUE(strut.ok()) << strut.error().message;
  EXPECT_LT((strut->direction - Eigen::Vector3d(0, 0, -1)).norm(), 1e-9);
  EXPECT_NEAR(strut->length, 8, 1e-6);
  ASSERT_EQ(strut->solids.size(), 1u);
  EXPECT_EQ(strut->solids[0].kind, Primitive::Kind::kBox);
}

TEST(Fixation, ACutawayAcrossTheShortestRayForcesTheNextWall) {
  BoxScene s;
  // A moving part's sweep lies under the axle: the floor cannot be reached.
  s.Block("wheel", Primitive::Box(Eigen::Vector3d(0, 0, 4), Eigen::Matrix3d::Identity(), Eigen::Vector3d(12, 12, 1)));
  auto strut = FindStrut(s.search, "axle", s.anchor, StrutDirections(*s.shape, s.anchor, &s.axis), 1.6);
  ASSERT_TRUE(strut.ok()) << strut.error().message;
  EXPECT_GT(strut->length, 8.5);
  EXPECT_GT(strut->direction.z(), -0.9);
  // What the strut's owner sweeps itself does not block it.
  BoxScene own;
  own.Block("axle", Primitive::Box(Eigen::Vector3d(0, 0, 4), Eigen::Matrix3d::Identity(), Eigen::Vector3d(12, 12, 1)));
  auto through = FindStrut(own.search, "axle", own.anchor, StrutDirections(*own.shape, own.anchor, &own.axis), 1.6);
  ASSERT_TRUE(through.ok());
  EXPECT_NEAR(through->length, 8, 1e-6);
}

TEST(Fixation, BlockedEverywhereIsANamedFailure) {
  BoxScene s;
  s.Block("gear_cage", Primitive::Cylinder(s.anchor, s.axis, 15, 30));
  auto strut = FindStrut(s.search, "axle_mid", s.anchor, StrutDirections(*s.shape, s.anchor, &s.axis), 1.6);
  ASSERT_FALSE(strut.ok());
  EXPECT_NE(strut.error().message.find("no strut can hold 'axle_mid'"), std::string::npos) << strut.error().message;
  EXPECT_NE(strut.error().message.find("cross a cutaway"), std::string::npos);
}

TEST(Fixation, ATooLongReachFails) {
  BoxScene s;
  s.search.max_length_mm = 5;
  auto strut = FindStrut(s.search, "axle", s.anchor, StrutDirections(*s.shape, s.anchor, &s.axis), 1.6);
  ASSERT_FALSE(strut.ok());
  EXPECT_NE(strut.error().message.find("reach no wall within 5 mm"), std::string::npos) << strut.error().message;
}

}  // namespace
}  // namespace cogform
