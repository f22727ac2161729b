// The viewport's colours without a window: after a drag the mechanism refuses, the components of
// the constraints that refused it and of what it conflicts with are orange, and the others are not.
#include "gui/part_colors.h"

#include <gtest/gtest.h>

#include "gui/open_worker.h"

namespace cogform::gui {
namespace {

TEST(PartColors, TheComponentsOfTheConstraintsThatRefusedADragAreOrange) {
  SolverWorker worker;
  WorkerView v = OpenAndWait(worker, "templates/drivetrain.json", "assets/car.obj");
  ASSERT_TRUE(v.has_session) << v.message;
  int wheel = v.mechanism->IndexOf("wheel_rr");
  ASSERT_GE(wheel, 0);
  for (int i = 0; i < static_cast<int>(v.mechanism->components.size()); ++i)
    EXPECT_FALSE(PartColor(v, i, {}) == kRefusingColor) << v.mechanism->components[i].id << " is orange before any step";
  // A wheel whose centre is 5 mm above the ground would need a 5 mm radius; the template allows
  // 12 mm at least.
  Eigen::Vector3d target = v.design.position(wheel);
  target.z() = 5;
  Command drag{Command::Kind::kDragTo};
  drag.component = wheel;
  drag.target = target;
  worker.Post(drag);
  worker.WaitIdle();
  v = worker.View();
  ASSERT_TRUE(v.message_is_error) << v.message;
  ASSERT_FALSE(v.rejected_by.empty()) << v.message;
  std::vector<bool> refusing(v.mechanism->components.size(), false);
  for (const auto& r : v.rejected_by)
    for (int c : r.components) refusing[c] = true;
  EXPECT_TRUE(refusing[wheel]) << Describe(v.rejected_by, 3);
  // What the drag conflicts with is tinted too, and said in the message.
  ASSERT_FALSE(v.conflict.empty()) << v.message;
  EXPECT_NE(v.message.find("remove one"), std::string::npos) << v.message;
  for (const auto& m : v.conflict)
    for (int c : m.components) refusing[c] = true;
  for (int i = 0; i < static_cast<int>(refusing.size()); ++i) {
    if (i == wheel) continue;  // it is the dragged one; pointed-at red wins while dragging
    if (refusing[i]) EXPECT_TRUE(PartColor(v, i, {}) == kRefusingColor) << v.mechanism->components[i].id;
    else EXPECT_FALSE(PartColor(v, i, {}) == kRefusingColor) << v.mechanism->components[i].id;
  }
  EXPECT_TRUE(PartColor(v, wheel, {}) == kRefusingColor);
  EXPECT_TRUE(PartColor(v, wheel, {-1, wheel, -1}) == kPointedColor);
  // The status bar's words come from the same values.
  EXPECT_NE(Describe(v.rejected_by, 3).find("off by"), std::string::npos);
}

}  // namespace
}  // namespace cogform::gui
