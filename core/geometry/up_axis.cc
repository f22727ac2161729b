#include "geometry/up_axis.h"

namespace cogform {

Result<char> ParseUpAxis(const std::string& text) {
  if (text == "x" || text == "y" || text == "z") return text[0];
  if (text == "auto") return 'a';
  return MakeError("--shape-up takes x, y, z or auto, not '" + text + "'");
}

std::string UpAxisName(char up) { return up == 'a' ? "auto" : std::string(1, up); }

}  // namespace cogform
