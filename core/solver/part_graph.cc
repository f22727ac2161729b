#include "solver/part_graph.h"

#include <algorithm>

namespace cogform {

PartGraph::PartGraph(int part_count, const std::vector<ConstraintTerm>& terms, const std::vector<char>& passable)
    : terms_of_(part_count), parts_of_(terms.size()), passable_(passable) {
  passable_.resize(part_count, 1);
  for (size_t t = 0; t < terms.size(); ++t) {
    std::vector<int>& parts = parts_of_[t];
    for (const BlockRef& b : terms[t].blocks)
      if (b.component >= 0 && b.component < part_count) parts.push_back(b.component);
    std::sort(parts.begin(), parts.end());
    parts.erase(std::unique(parts.begin(), parts.end()), parts.end());
    for (int p : parts) terms_of_[p].push_back(static_cast<int>(t));
  }
}

std::vector<int> PartGraph::Within(int from, int hops) const {
  if (from < 0 || from >= part_count()) return {};
  std::vector<int> distance(terms_of_.size(), -1);
  std::vector<char> term_seen(parts_of_.size(), 0);
  std::vector<int> order = {from};
  distance[from] = 0;
  for (size_t next = 0; next < order.size(); ++next) {
    const int p = order[next];
    if (distance[p] >= hops || (p != from && !passable_[p])) continue;
    for (int t : terms_of_[p]) {
      if (term_seen[t]) continue;  // a term read by many parts is walked once
      term_seen[t] = 1;
      for (int q : parts_of_[t])
        if (distance[q] < 0) {
          distance[q] = distance[p] + 1;
          order.push_back(q);
        }
    }
  }
  return order;
}

}  // namespace cogform
