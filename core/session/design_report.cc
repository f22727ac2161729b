#include "session/design_report.h"

#include <algorithm>
#include <cstdio>
#include <set>

#include "constraints/expand_template.h"
#include "util/statistics.h"

namespace cogform {

StepStatistics StatisticsOf(const std::vector<StepRecord>& log, const std::string& prefix) {
  std::vector<double> ms, solved;
  StepStatistics s;
  for (const auto& r : log) {
    if (r.action.rfind(prefix, 0) != 0) continue;
    ms.push_back(r.report.milliseconds);
    s.iterations += r.report.iterations;
    s.halvings += r.report.halvings;
    s.rejected += !r.report.accepted();
    solved.push_back(r.report.parts_solved);
  }
  s.median_parts_solved = Median(solved);
  s.count = static_cast<int>(ms.size());
  s.median_ms = Median(ms);
  s.min_ms = ms.empty() ? 0 : *std::min_element(ms.begin(), ms.end());
  s.max_ms = ms.empty() ? 0 : *std::max_element(ms.begin(), ms.end());
  return s;
}

DesignReport MakeDesignReport(const Session& session) {
  const MechanismTemplate& t = session.mechanism();
  DesignReport r;
  r.hard_tolerance_mm = session.solver().options().hard_tolerance_mm;
  // Components the solver keeps inside the shape: the inside ones, and with a segmentation the
  // handles held in their part's solid.
  std::set<int> contained;
  for (const auto& v : session.solver().Evaluate()) {
    r.terms.push_back({v.term->name, v.term->functor, v.term->category, v.term->components, v.term->is_hard, v.max_abs_residual});
    if (v.term->is_hard) r.max_hard_residual = std::max(r.max_hard_residual, v.max_abs_residual);
    if (v.term->functor == "containment") contained.insert(v.term->components[0]);
  }
  r.energy = session.solver().Energy();
  r.containment_energy = session.solver().ContainmentEnergy();
  r.containment = session.VerifyContainment();
  if (HasOutsideParts(t)) r.outside = session.VerifyOutside();
  if (const ShapeSegmentation* seg = session.segmentation())
    r.parts = CheckPartContainment(t, session.shape(), *seg, session.design());
  r.wheel_speeds = session.WheelSpeeds();
  for (const auto& term : session.solver().hard_terms())
    (term.category == ConstraintCategory::kMechanical ? r.counts.mechanical_terms : r.counts.functional_terms)++;
  r.counts.collision_pairs = session.solver().collision_pair_count();
  r.counts.components = static_cast<int>(t.components.size());
  r.counts.connections = static_cast<int>(t.connections.size());
  r.counts.handles_on_pins = static_cast<int>(HandlesOnPins(t).size());
  r.counts.functional_specs = static_cast<int>(t.functionals.size());
  r.counts.containment_components = static_cast<int>(contained.size());
  r.drag_steps = StatisticsOf(session.log(), "drag");
  r.releases = StatisticsOf(session.log(), "release");
  return r;
}

DesignVerdict DesignReport::verdict() const {
  if (max_hard_residual > hard_tolerance_mm) return DesignVerdict::kViolatesHardConstraints;
  if (!containment.is_ok) return DesignVerdict::kNotContained;
  if (outside && !outside->is_ok) return DesignVerdict::kOutsidePartInside;
  if (parts && !parts->is_ok) return DesignVerdict::kNotInItsPart;
  return DesignVerdict::kValid;
}

std::string DesignReport::VerdictMessage() const {
  switch (verdict()) {
    case DesignVerdict::kValid: return "";
    case DesignVerdict::kViolatesHardConstraints: return "the result violates hard constraints (see design.json)";
    case DesignVerdict::kNotContained:
      return "the mechanism does not fit inside the shape: " + containment.worst_component + " is short of clearance";
    case DesignVerdict::kOutsidePartInside: {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.3f", -outside->min_margin_mm);
      return outside->worst_component + " must stay outside the shape but its outer half is " + buf + " mm short of d_gap outside it";
    }
    case DesignVerdict::kNotInItsPart: return "a part is not inside its part of the shape: " + parts->message;
  }
  return "";
}

}  // namespace cogform
