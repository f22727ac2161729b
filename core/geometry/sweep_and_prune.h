// Broad phase over balls: the pairs that may be close, without looking at all n^2 of them.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <vector>

namespace cogform {

// Sorts the balls (centre, radius) of `parts` along x and sweeps: calls visit(a, b) for every
// pair whose x-intervals come within `reach` of each other, a superset of the pairs whose balls
// do. The work grows with the number of close pairs, not with n^2. The order of the pairs, and
// which of the two comes first, is not defined. Centres and radii must be finite.
template <typename Visit>
void SweepAndPrune(std::vector<int> parts, const std::vector<Eigen::Vector3d>& centre, const std::vector<double>& radius,
                   double reach, Visit visit) {
  std::sort(parts.begin(), parts.end(), [&](int a, int b) { return centre[a].x() - radius[a] < centre[b].x() - radius[b]; });
  for (size_t p = 0; p < parts.size(); ++p) {
    const int a = parts[p];
    for (size_t q = p + 1; q < parts.size(); ++q) {
      const int b = parts[q];
      if (centre[b].x() - radius[b] > centre[a].x() + radius[a] + reach) break;
      visit(a, b);
    }
  }
}

}  // namespace cogform
