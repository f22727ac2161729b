// A steady drag moves every part much as the step before it did. Starting a drag step's
// projection where the last accepted step's motion continues, instead of where that step ended,
// leaves the projection a short correction rather than the whole motion again. The start is
// only a guess: the projection still decides what is valid.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <vector>

#include "model/design.h"
#include "model/mechanism_template.h"

namespace cogform {

class DragContinuation {
 public:
  // The accepted step that took the parts from `before` to `after` while `component` was dragged,
  // in `iterations` of projection.
  void Remember(int component, const std::vector<ComponentState>& before, const std::vector<ComponentState>& after,
                int iterations);
  int iterations() const { return iterations_; }
  // The most iterations a projection from the continued start may take. One that needs more than
  // the whole last step did is crawling along the manifold from a poor guess (a linkage past a
  // hinge kink: 693 iterations where the plain start took 8), and the plain start is tried.
  int budget() const { return std::max(kLeastBudget, iterations_); }
  static constexpr int kLeastBudget = 50;
  void Forget() { component_ = -1; }

  // How much of the last step a new drag of `component` by `displacement` (of the dragged part,
  // from `current`) continues, in [0, 1]: its projection on the last step's motion. 0 when another
  // part was dragged, when anything moved the parts since that step, or when the drag turned back.
  double ShareFor(int component, const Eigen::Vector3d& displacement, const std::vector<ComponentState>& current) const;

  // parts += share * (after - before), every part: positions, axes (kept unit) and free scalars
  // (kept within their bounds).
  void Continue(double share, const std::vector<ComponentSpec>& components, std::vector<ComponentState>* parts) const;

 private:
  int component_ = -1;
  Eigen::Vector3d moved_ = Eigen::Vector3d::Zero();  // the dragged part's displacement in that step
  std::vector<ComponentState> before_, after_;
  int iterations_ = 0;
};

}  // namespace cogform
