#include "kinematics/motion_verdict.h"

#include "util/text_format.h"

namespace cogform {
namespace {

std::string Mm(double v) { return Printf("%.3f mm", v); }

}  // namespace

MotionVerdict JudgeMotion(const SimulationResult& r) {
  using K = MotionVerdict::Kind;
  for (const auto& run : r.runs)
    for (const auto& m : run.parts)
      if (m.handle_spread_mm > kPartSpreadMm)
        return {K::kPartTears, "a part of the shape would tear: " + m.part + "'s handles move apart by " +
                                   Mm(m.handle_spread_mm) + " (" + m.spread_handle + ", sample " +
                                   std::to_string(m.spread_sample) + " of " + run.component + "'s " + run.role + ")"};
  for (const auto& run : r.runs)
    if (!run.lockups.empty())
      return {K::kLocksUp, "the mechanism locks up during " + run.component + "'s " + run.role + " at sample " +
                               std::to_string(run.lockups[0].sample) + ": " + run.lockups[0].what};
  if (!r.is_collision_free() && r.worst_run >= 0) {
    const DriverRun& run = r.runs[r.worst_run];
    return {K::kCollides, "the motion brings " + run.worst_a + " and " + run.worst_b + " to " +
                              Mm(run.worst_clearance_mm) + " (d_gap " + Printf("%.2f", r.d_gap) + ") during " + run.component + "'s " +
                              run.role + ", at sample " + std::to_string(run.worst_sample)};
  }
  for (const auto& run : r.runs)
    if (run.worst_containment_sample >= 0 && run.worst_containment_margin_mm < 0)
      return {K::kLeavesTheShape, "the motion carries " + run.worst_contained + " out of the shape: it is " +
                                      Mm(-run.worst_containment_margin_mm) + " short of clearance during " +
                                      run.component + "'s " + run.role + ", at sample " +
                                      std::to_string(run.worst_containment_sample)};
  return {};
}

}  // namespace cogform
