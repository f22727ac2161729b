#include "session/edit_history.h"

#include "util/result.h"

namespace cogform {

void EditHistory::Reset(SessionState initial) {
  entries_.clear();
  entries_.push_back({std::move(initial), "open"});
  cursor_ = 0;
}

void EditHistory::Push(SessionState after, std::string label) {
  COGFORM_CHECK(!entries_.empty());
  entries_.resize(cursor_ + 1);
  entries_.push_back({std::move(after), std::move(label)});
  cursor_ = entries_.size() - 1;
}

const SessionState* EditHistory::Undo(std::string* label) {
  if (!can_undo()) return nullptr;
  if (label) *label = entries_[cursor_].label;
  --cursor_;
  return &entries_[cursor_].state;
}

const SessionState* EditHistory::Redo(std::string* label) {
  if (!can_redo()) return nullptr;
  ++cursor_;
  if (label) *label = entries_[cursor_].label;
  return &entries_[cursor_].state;
}

}  // namespace cogform
