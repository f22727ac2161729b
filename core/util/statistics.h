// Summaries of measured samples (step times, frame times), one definition for every report.
#pragma once

#include <algorithm>
#include <vector>

namespace cogform {

// The middle value; the mean of the two middle ones for an even count; 0 for none.
inline double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace cogform
