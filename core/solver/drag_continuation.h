// A steady drag moves every part much as the step before it did. Starting a drag step's
// projection where the last accepted step's motion continues, instead of where that step ended,
// leaves the projection a short correction rather than the whole motion again. The start is
// only a guess: the projection still decides what is valid.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "model/design.h"
#include "model/mechanism_template.h"

namespace cogform {

class DragContinuation {
 public:
  // The accepted step that took the parts from `before` to `after` while `component` was dragged.
  void Remember(int component, const std::vector<ComponentState>& before, const std::vector<ComponentState>& after);
  // The most iterations a projection from a continued start may take. A good guess needs a few;
  // one that needs more is crawling along the manifold from a poor one (a linkage past a hinge
  // kink: 693 iterations where the plain start took 8), and the plain start is tried instead.
  // 50, measured against the larger of 50 and the last step's iterations on 20 scripts and the
  // editor's WIND-UP: as fast on the 20 with fewer rejections, and WIND-UP's editor step 20 ms
  // instead of 45.
  static constexpr int kBudget = 50;

  // How much of the last step a new drag of `component` by `displacement` (of the dragged part,
  // from `current`) continues, in [0, 1]: its projection on the last step's motion. 0 when another
  // part was dragged, when anything moved the parts since that step, or when the drag turned back.
  double ShareFor(int component, const Eigen::Vector3d& displacement, const std::vector<ComponentState>& current) const;

  // parts += share * (after - before), every part: positions, axes (kept unit) and free scalars
  // (kept within their bounds).
  void Continue(double share, const std::vector<ComponentSpec>& components, std::vector<ComponentState>* parts) const;

 private:
  int component_ = -1;
  std::vector<ComponentState> before_, after_;
};

}  // namespace cogform
