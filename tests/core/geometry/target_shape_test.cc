#include "geometry/target_shape.h"

#include <gtest/gtest.h>

#include "support/shapes.h"

namespace cogform {
namespace {

TEST(TargetShape, UpAxisSizeAndPlacement) {
  // A box 2 x 10 x 4 in file units with +Y up: in cogform Z is up, and with size 100 the longest
  // side (10, now vertical) becomes 100 mm; the lowest point sits on z = 0, centred in x, y.
  ShapeOptions o;
  o.up = 'y';
  o.size_mm = 100;
  o.yaw_deg = 0;
  auto s = PrepareTargetShape(testing::MakeBox({0, 0, 0}, {2, 10, 4}), "box", o, {1, 1, 1});
  ASSERT_TRUE(s.ok()) << s.error().message;
  Box3 b = BoundingBox((*s)->mesh);
  EXPECT_NEAR(b.size().z(), 100, 1e-9);
  EXPECT_NEAR(b.size().x(), 20, 1e-9);
  EXPECT_NEAR(b.size().y(), 40, 1e-9);
  EXPECT_NEAR(b.min.z(), 0, 1e-9);
  EXPECT_NEAR(b.center().x(), 0, 1e-9);
  EXPECT_NEAR(b.center().y(), 0, 1e-9);
  EXPECT_LT((*s)->exact->SignedDistance({0, 0, 50}), 0);
}

TEST(TargetShape, AutomaticYawAlignsTheLongSides) {
  ShapeOptions o;
  auto s = PrepareTargetShape(testing::MakeBox({0, 0, 0}, {10, 50, 10}), "box", o, {200, 80, 50});
  ASSERT_TRUE(s.ok());
  Box3 b = BoundingBox((*s)->mesh);
  EXPECT_NEAR(b.size().x(), 50, 1e-9);  // turned to lie along x like the mechanism
}

TEST(TargetShape, OpenMeshIsRefusedWithTheReason) {
  Mesh m = testing::MakeBox({0, 0, 0}, {1, 1, 1});
  m.triangles.erase(m.triangles.begin());
  auto s = PrepareTargetShape(m, "holey.obj", ShapeOptions{}, {1, 1, 1});
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("holey.obj: the mesh is open"), std::string::npos) << s.error().message;
}

TEST(TargetShape, BadUpAxis) {
  EXPECT_FALSE(ParseUpAxis("w").ok());
  EXPECT_EQ(*ParseUpAxis("y"), 'y');
  EXPECT_EQ(*ParseUpAxis("auto"), 'a');
  EXPECT_EQ(UpAxisName('a'), "auto");
}

// A figure standing along its file's y (10 x 50 x 8) and a car's mechanism, long and low
// (200 x 80 x 50): auto lays the figure down on its z axis, long side along the car's; a tall
// mechanism keeps it standing.
TEST(TargetShape, AutomaticUpAxisGivesTheMechanismTheMostRoom) {
  ShapeOptions o;
  o.up = 'a';
  Mesh figure = testing::MakeBox({0, 0, 0}, {10, 50, 8});
  auto lying = PrepareTargetShape(figure, "figure", o, {200, 80, 50});
  ASSERT_TRUE(lying.ok()) << lying.error().message;
  EXPECT_EQ((*lying)->up, 'z');
  Box3 b = BoundingBox((*lying)->mesh);
  EXPECT_NEAR(b.size().z(), 8, 1e-9);
  EXPECT_NEAR(b.size().x(), 50, 1e-9);
  EXPECT_NE((*lying)->up_why.find("z axis is put up"), std::string::npos) << (*lying)->up_why;
  auto standing = PrepareTargetShape(figure, "figure", o, {40, 30, 150});
  ASSERT_TRUE(standing.ok());
  EXPECT_EQ((*standing)->up, 'y');
  EXPECT_NEAR(BoundingBox((*standing)->mesh).size().z(), 50, 1e-9);
  // A given axis is kept, with nothing to say.
  o.up = 'x';
  auto given = PrepareTargetShape(figure, "figure", o, {200, 80, 50});
  ASSERT_TRUE(given.ok());
  EXPECT_EQ((*given)->up, 'x');
  EXPECT_TRUE((*given)->up_why.empty());
}

}  // namespace
}  // namespace cogform
