#include "session/edit_history.h"

#include <gtest/gtest.h>

namespace cogform {
namespace {

SessionState StateWithGap(double gap) {
  SessionState s;
  s.fabrication.min_gap = gap;
  return s;
}

TEST(EditHistory, UndoRedoWalkTheStatesAndANewEditDropsTheRedoBranch) {
  EditHistory h;
  h.Reset(StateWithGap(0));
  EXPECT_FALSE(h.can_undo());
  EXPECT_EQ(h.Undo(), nullptr);
  h.Push(StateWithGap(1), "one");
  h.Push(StateWithGap(2), "two");
  EXPECT_EQ(h.next_undo(), "two");
  std::string label;
  const SessionState* s = h.Undo(&label);
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(label, "two");
  EXPECT_EQ(s->fabrication.min_gap, 1);
  EXPECT_EQ(h.Undo()->fabrication.min_gap, 0);
  EXPECT_FALSE(h.can_undo());
  EXPECT_EQ(h.next_redo(), "one");
  EXPECT_EQ(h.Redo(&label)->fabrication.min_gap, 1);
  EXPECT_EQ(label, "one");
  h.Push(StateWithGap(3), "three");  // "two" is gone
  EXPECT_FALSE(h.can_redo());
  EXPECT_EQ(h.size(), 3u);
  EXPECT_EQ(h.Undo()->fabrication.min_gap, 1);
  EXPECT_EQ(h.Redo()->fabrication.min_gap, 3);
  EXPECT_EQ(h.Redo(), nullptr);
}

}  // namespace
}  // namespace cogform
