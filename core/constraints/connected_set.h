// Which pairs of a template's parts are connected (ConnectedPairs: no COLLISION between them),
// looked up per part in a sorted list: the solver's broad phase and the motion check ask it for
// every pair they sweep.
#pragma once

#include <vector>

#include "model/mechanism_template.h"

namespace cogform {

class ConnectedSet {
 public:
  ConnectedSet() = default;
  explicit ConnectedSet(const MechanismTemplate& t);
  bool Contains(int a, int b) const;
  // The pairs that are not connected: n (n - 1) / 2 less the connected ones.
  long long unconnected_count() const { return unconnected_; }

 private:
  std::vector<std::vector<int>> of_;  // per part: the parts it is connected to, sorted
  long long unconnected_ = 0;
};

}  // namespace cogform
