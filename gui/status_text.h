// The editor's status line: what the last step did, in words, and the states a user has to know
// about (paused, refused by which constraints, a shape field still being built).
#pragma once

#include <string>

#include "gui/solver_worker.h"

namespace cogform::gui {

std::string StatusText(const WorkerView& view);

}  // namespace cogform::gui
