// The shape's up axis as users write it (--shape-up, a session's shape_options.up).
#pragma once

#include <string>

#include "util/result.h"

namespace cogform {

// "x", "y", "z" or "auto" ('a'), and back.
Result<char> ParseUpAxis(const std::string& text);
std::string UpAxisName(char up);

}  // namespace cogform
