// An OpenGL shader program from the sources of its two stages, for the viewport's renderer and
// the UI layer.
#pragma once

#include <string>

namespace cogform::gui {

// The linked program, or 0 with what went wrong in `error` (the compiler's log when a stage does
// not compile).
unsigned LinkProgram(const char* vertex_source, const char* fragment_source, std::string* error);

}  // namespace cogform::gui
