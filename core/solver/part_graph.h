// The parts of a mechanism and the hard terms that read them, as a graph: two parts are one hop
// apart when one term reads both. A drag step of a large mechanism solves only the parts a few
// hops from the dragged one (MechanismSolver, SolverOptions::local_drag_min_parts): the change
// a drag makes dies out a few constraints away, and the rest can stay where they are.
#pragma once

#include <vector>

#include "constraints/constraint_term.h"

namespace cogform {

class PartGraph {
 public:
  PartGraph() = default;
  // passable[i] false: part i can be reached but is not passed through (a ground plane, which
  // every wheel touches, or a part held still: neither carries a change on).
  PartGraph(int part_count, const std::vector<ConstraintTerm>& terms, const std::vector<char>& passable);

  // The parts at most `hops` from `from` (from itself at 0), in order of distance.
  std::vector<int> Within(int from, int hops) const;
  // The indices (into the terms given) of the terms that read `part`.
  const std::vector<int>& TermsOf(int part) const { return terms_of_[part]; }
  int part_count() const { return static_cast<int>(terms_of_.size()); }

 private:
  std::vector<std::vector<int>> terms_of_;  // per part
  std::vector<std::vector<int>> parts_of_;  // per term, each part once
  std::vector<char> passable_;
};

}  // namespace cogform
