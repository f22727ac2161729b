#include "constraints/connected_set.h"

#include <algorithm>

#include "constraints/expand_template.h"

namespace cogform {

ConnectedSet::ConnectedSet(const MechanismTemplate& t) {
  const long long n = static_cast<long long>(t.components.size());
  of_.assign(t.components.size(), {});
  const auto connected = ConnectedPairs(t);
  for (auto [a, b] : connected) of_[a].push_back(b), of_[b].push_back(a);
  for (auto& list : of_) std::sort(list.begin(), list.end());
  unconnected_ = n * (n - 1) / 2 - static_cast<long long>(connected.size());
}

bool ConnectedSet::Contains(int a, int b) const {
  if (a < 0 || a >= static_cast<int>(of_.size())) return false;
  const auto& list = of_[a];
  return std::binary_search(list.begin(), list.end(), b);
}

}  // namespace cogform
