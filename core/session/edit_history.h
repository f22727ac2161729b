// Undo and redo over session states: each finished edit (a drag released, a constraint removed,
// a parameter or shape changed) pushes the state after it; undo steps back one state.
#pragma once

#include <string>
#include <vector>

#include "session/session_state.h"

namespace cogform {

class EditHistory {
 public:
  // The state before any edit; clears the history.
  void Reset(SessionState initial);
  // The state after an edit named label ("drag wheel_rl"); drops the states that were undone.
  void Push(SessionState after, std::string label);

  // The current state came to something else without an edit of its own (an edited shape's own
  // distance field arrived and the mechanism was re-solved in it): redo and undo now lead there.
  void Amend(SessionState now) { entries_[cursor_].state = std::move(now); }

  bool can_undo() const { return cursor_ > 0; }
  bool can_redo() const { return cursor_ + 1 < entries_.size(); }
  // The state to go back to, or null when there is nothing to undo; label of the undone edit.
  const SessionState* Undo(std::string* label = nullptr);
  const SessionState* Redo(std::string* label = nullptr);
  const SessionState& current() const { return entries_[cursor_].state; }
  size_t size() const { return entries_.size(); }
  // The label of the edit redo would replay / undo would take back ("" when none).
  std::string next_undo() const { return can_undo() ? entries_[cursor_].label : ""; }
  std::string next_redo() const { return can_redo() ? entries_[cursor_ + 1].label : ""; }

 private:
  struct Entry {
    SessionState state;
    std::string label;  // the edit that led to this state
  };
  std::vector<Entry> entries_;
  size_t cursor_ = 0;
};

}  // namespace cogform
