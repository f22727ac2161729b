// The state of an edit script being replayed by the editor (see script_player.cc).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "gui/editor.h"
#include "io/edit_script.h"

namespace cogform::gui {

struct Editor::ScriptPlayer {
  enum class Phase { kWaitIdle, kHover, kMove, kDone };
  std::vector<Edit> edits;
  size_t next = 0;
  Phase phase = Phase::kWaitIdle;
  size_t step = 0;
  Eigen::Vector3d start = Eigen::Vector3d::Zero();  // where the dragged part was at the press (for "by")
  int frames_in_phase = 0;
  int drags_done = 0;
  bool sticky_pending = false;  // a sticky.png is due once the release has been solved
};

}  // namespace cogform::gui
