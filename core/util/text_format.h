#pragma once
#include <cstdio>
#include <string>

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

}  // namespace cogform
