#include "solver/drag_continuation.h"

#include <gtest/gtest.h>

namespace cogform {
namespace {

ComponentState Part(double x, double angle, double radius) {
  ComponentState p{};
  p.x[0] = x;
  p.d[0] = std::cos(angle), p.d[1] = std::sin(angle);
  p.s[0] = radius;
  return p;
}

TEST(DragContinuation, TheShareIsHowMuchOfTheLastStepTheNewDragRepeats) {
  DragContinuation c;
  const std::vector<ComponentState> before = {Part(0, 0, 5), Part(10, 0, 5)};
  const std::vector<ComponentState> after = {Part(1, 0, 5), Part(10.5, 0, 5)};
  const Eigen::Vector3d moved(1, 0, 0);
  EXPECT_EQ(c.ShareFor(0, moved, after), 0) << "nothing remembered yet";
  c.Remember(0, before, after);
  EXPECT_DOUBLE_EQ(c.ShareFor(0, moved, after), 1);
  EXPECT_DOUBLE_EQ(c.ShareFor(0, 0.5 * moved + Eigen::Vector3d(0, 3, 0), after), 0.5) << "the part along the last motion";
  EXPECT_DOUBLE_EQ(c.ShareFor(0, 4 * moved, after), 1) << "never more than the step it knows";
  EXPECT_EQ(c.ShareFor(0, -moved, after), 0) << "a drag turned back continues nothing";
  EXPECT_EQ(c.ShareFor(1, moved, after), 0) << "another part dragged";
  std::vector<ComponentState> since = after;
  since[1].s[0] += 1e-9;
  EXPECT_EQ(c.ShareFor(0, moved, since), 0) << "the parts moved since that step";
}

TEST(DragContinuation, EveryPartGoesOnAsItMovedWithItsAxisUnitAndItsScalarsInBounds) {
  std::vector<ComponentSpec> specs(2);
  specs[0].bounds[0] = {4, 5.5};
  specs[1].bounds[0] = {5, 5};  // fixed
  std::vector<ComponentState> before = {Part(0, 0, 4), Part(10, 0, 5)};
  std::vector<ComponentState> after = {Part(1, 0.2, 5), Part(10.5, -0.1, 5)};
  before[1].s[0] = 4;  // a fixed scalar is left as it is, whatever the step did
  DragContinuation c;
  c.Remember(0, before, after);
  std::vector<ComponentState> parts = after;
  c.Continue(0.5, specs, &parts);
  EXPECT_DOUBLE_EQ(parts[0].x[0], 1.5);
  EXPECT_DOUBLE_EQ(parts[1].x[0], 10.75);
  for (const ComponentState& p : parts) EXPECT_NEAR(std::hypot(p.d[0], p.d[1], p.d[2]), 1, 1e-12);
  EXPECT_NEAR(std::atan2(parts[0].d[1], parts[0].d[0]), 0.3, 2e-3) << "half a step more of the turn";
  EXPECT_DOUBLE_EQ(parts[0].s[0], 5.5) << "half the step's growth of 1";
  EXPECT_DOUBLE_EQ(parts[1].s[0], 5);
  parts = after;
  c.Continue(1, specs, &parts);
  EXPECT_DOUBLE_EQ(parts[0].s[0], 5.5) << "6 is clamped to the bound";
  std::vector<ComponentState> unchanged = after;
  c.Continue(0, specs, &unchanged);
  EXPECT_TRUE(SameStates(unchanged, after));
}

}  // namespace
}  // namespace cogform
