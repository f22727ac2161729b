// The status line's words for each state a user has to know about, without a window.
#include "gui/status_text.h"

#include <gtest/gtest.h>

namespace cogform::gui {
namespace {

TEST(StatusText, SaysWhenPausedWhatRefusedAStepAndWhileAShapesOwnFieldIsBuilt) {
  WorkerView v;
  v.message = "moved";
  EXPECT_EQ(StatusText(v), "moved");
  // What the worker publishes between a shape edit and the arrival of the shape's own field.
  v.is_refining_shape = true;
  EXPECT_EQ(StatusText(v), "moved  (building the edited shape's own distance field: a little more room may follow)");
  v.is_refining_shape = false;
  v.is_paused = true;
  EXPECT_EQ(StatusText(v), "[paused] moved");
  v.is_paused = false;
  v.message = "rejected: the mechanism cannot follow this drag";
  v.rejected_by = {{"wheel_rr: radius in [12, 40]", {3}, 7, "components[3]"}};
  EXPECT_EQ(StatusText(v), "rejected: the mechanism cannot follow this drag -- refused by: wheel_rr: radius in [12, 40] (off by 7)");
}

}  // namespace
}  // namespace cogform::gui
