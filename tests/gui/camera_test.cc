#include "gui/camera.h"
#include "gui/view_json.h"

#include <gtest/gtest.h>

#include <cmath>

namespace cogform::gui {
namespace {

TEST(OrbitCamera, ProjectAndRayAreInverse) {
  OrbitCamera c;
  c.Frame({-100, -40, 0}, {100, 40, 60}, 640.0 / 760);
  c.Orbit(35, -12);
  c.Pan(20, 7, 760);
  Eigen::Vector3d p(31, -12, 17);
  Eigen::Vector2d px;
  ASSERT_TRUE(c.Project(p, 640, 760, &px));
  Eigen::Vector3d o, d;
  c.Ray(px.x(), px.y(), 640, 760, &o, &d);
  // The ray through the projected pixel passes through the point.
  Eigen::Vector3d w = p - o;
  EXPECT_LT((w - w.dot(d) * d).norm(), 1e-9);
  EXPECT_FALSE(c.Project(c.eye() - 10 * c.forward(), 640, 760, &px));  // behind the eye
}

// A millimetre across the view at a point spans PixelsPerMm pixels where Project puts it.
TEST(OrbitCamera, PixelsPerMmIsWhatProjectShows) {
  OrbitCamera c;
  c.Frame({-100, -40, 0}, {100, 40, 60}, 640.0 / 760);
  c.Orbit(35, -12);
  const Eigen::Vector3d p(31, -12, 17);
  Eigen::Vector2d a, b;
  ASSERT_TRUE(c.Project(p, 640, 760, &a));
  ASSERT_TRUE(c.Project(p + 1.0 * c.right(), 640, 760, &b));
  EXPECT_NEAR((b - a).norm(), c.PixelsPerMm(p, 760), 0.01 * c.PixelsPerMm(p, 760));
  const double near = c.PixelsPerMm(c.eye() + 10 * c.forward(), 760), far = c.PixelsPerMm(c.eye() + 1000 * c.forward(), 760);
  EXPECT_NEAR(near / far, 100, 1e-6);
  EXPECT_TRUE(std::isinf(c.PixelsPerMm(c.eye() - 10 * c.forward(), 760)));  // behind the eye
}

TEST(OrbitCamera, FrameFitsTheBoxInANarrowView) {
  OrbitCamera c;
  Eigen::Vector3d lo(-150, -50, 0), hi(150, 50, 80);
  c.Frame(lo, hi, 0.6);
  for (int i = 0; i < 8; ++i) {
    Eigen::Vector3d corner(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
    Eigen::Vector2d px;
    ASSERT_TRUE(c.Project(corner, 600, 1000, &px));
    EXPECT_GE(px.x(), 0);
    EXPECT_LT(px.x(), 600);
    EXPECT_GE(px.y(), 0);
    EXPECT_LT(px.y(), 1000);
  }
}

TEST(OrbitCamera, ZoomMovesTowardsTheTargetAndOrbitKeepsTheDistance) {
  OrbitCamera c;
  c.Frame({-10, -10, 0}, {10, 10, 10}, 1);
  double d = c.distance();
  c.Orbit(100, 50);
  EXPECT_NEAR(c.distance(), d, 1e-12);
  c.Zoom(2);
  EXPECT_LT(c.distance(), d);
  EXPECT_NEAR(c.up().dot(c.forward()), 0, 1e-12);
}

TEST(OrbitCamera, ThePoseRoundTripsThroughJsonAndWhatIsNotACameraIsRefusedWhole) {
  OrbitCamera c;
  c.Frame({-10, -10, 0}, {10, 10, 10}, 1);
  c.Orbit(12, 3);
  auto back = CameraPoseFromJson(CameraPoseToJson(c.pose()));
  ASSERT_TRUE(back);
  OrbitCamera d;
  d.SetPose(*back);
  EXPECT_EQ(CameraPoseToJson(d.pose()), CameraPoseToJson(c.pose()));
  EXPECT_EQ(d.eye(), c.eye());
  EXPECT_FALSE(CameraPoseFromJson(nlohmann::json{{"target", {1, 2}}}));
  EXPECT_FALSE(CameraPoseFromJson(nlohmann::json("camera")));
  // One bad number refuses the whole object (the old reader had set the target's first value).
  EXPECT_FALSE(CameraPoseFromJson(nlohmann::json{{"target", {1, "x", 3}}, {"distance", 5}, {"yaw", 0}, {"pitch", 0}}));
  // A session's view keeps the camera under "camera"; a view without one gives none.
  auto kept = CameraOfSessionView(SessionViewToJson(c.pose()));
  ASSERT_TRUE(kept);
  EXPECT_EQ(kept->target, c.pose().target);
  EXPECT_FALSE(CameraOfSessionView(nlohmann::json::object()));
  // A pose out of reach is brought within what Zoom and Orbit allow.
  CameraPose far = c.pose();
  far.distance = 1e9, far.pitch = 3;
  d.SetPose(far);
  EXPECT_LE(d.distance(), 1e5);
  EXPECT_LE(d.pose().pitch, 1.55);
}

}  // namespace
}  // namespace cogform::gui
