#include "solver/solver_options.h"

namespace cogform {

const char* ProjectionMethodName(ProjectionMethod m) {
  return m == ProjectionMethod::kFast ? "fast" : "paper";
}

Status SolverOptions::Validate() const {
  if (!(hard_tolerance_mm > 0)) return MakeError("solver: hard_tolerance_mm must be positive");
  if (!(containment_weight > 0)) return MakeError("solver: containment_weight must be positive");
  if (!(initial_step_mm >= min_step_mm && min_step_mm > 0))
    return MakeError("solver: need initial_step_mm >= min_step_mm > 0");
  if (max_iterations < 1) return MakeError("solver: max_iterations must be at least 1");
  if (stall_iterations < 0 || !(stall_share >= 0 && stall_share < 1) || !(stall_cost >= 0))
    return MakeError("solver: need stall_iterations >= 0, 0 <= stall_share < 1 and stall_cost >= 0");
  if (broad_phase_margin_mm < 0) return MakeError("solver: broad_phase_margin_mm must not be negative");
  if (local_drag_min_parts < 0 || local_drag_hops < 1)
    return MakeError("solver: need local_drag_min_parts >= 0 and local_drag_hops >= 1");
  return Ok{};
}

}  // namespace cogform
