#pragma once
#include <cstdio>
#include <string>
#include <vector>

namespace cogform {

// printf-style formatting into a string, for the numbers in messages ("%.3f mm").
template <typename... Args>
std::string Printf(const char* format, Args... args) {
  const int n = std::snprintf(nullptr, 0, format, args...);
  if (n <= 0) return "";
  std::string out(static_cast<size_t>(n), '\0');
  std::snprintf(out.data(), out.size() + 1, format, args...);
  return out;
}

// The items joined with ", ", the last one with `last` instead: {"a", "b", "c"}, " or " -> "a, b or c".
inline std::string JoinWords(const std::vector<std::string>& items, const char* last = ", ") {
  std::string out;
  for (size_t k = 0; k < items.size(); ++k) out += (k == 0 ? "" : k + 1 == items.size() ? last : ", ") + items[k];
  return out;
}

}  // namespace cogform
