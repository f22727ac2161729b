// What a design is worth, as values: the residual of every term, containment of the inside parts
// (Embree), of the outside parts and of the segmentation's parts, wheel speeds, step statistics,
// and one verdict. The CLI's exit code and message come from it, design.json writes it, and
// nothing reads a verdict back out of JSON.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "constraints/constraint_term.h"
#include "geometry/containment_check.h"
#include "geometry/part_containment.h"
#include "session/session.h"

namespace cogform {

struct StepStatistics {
  int count = 0;
  double median_ms = 0, min_ms = 0, max_ms = 0;
  int iterations = 0, halvings = 0, rejected = 0;
  double median_parts_solved = 0;  // StepReport::parts_solved: fewer than all for a large mechanism's drags
};
// Over the steps whose action starts with prefix ("drag", "release").
StepStatistics StatisticsOf(const std::vector<StepRecord>& log, const std::string& prefix);

struct TermResidual {
  std::string name, functor;
  ConstraintCategory category;
  std::vector<int> components;
  bool is_hard = true;
  double residual = 0;
};

// The paper's counts (Fig. 11) and the terms they expand to.
struct DesignCounts {
  int components = 0, connections = 0, handles_on_pins = 0, functional_specs = 0, containment_components = 0;
  int mechanical_terms = 0, functional_terms = 0;
  long long collision_pairs = 0;  // every unconnected pair; terms lists only those within reach
};

enum class DesignVerdict { kValid, kViolatesHardConstraints, kNotContained, kOutsidePartInside, kNotInItsPart };

struct DesignReport {
  std::vector<TermResidual> terms;
  double max_hard_residual = 0, hard_tolerance_mm = 0;
  double energy = 0, containment_energy = 0;
  ContainmentCheck containment;                     // the inside parts
  std::optional<ContainmentCheck> outside;          // when the template keeps parts outside
  std::optional<PartContainmentCheck> parts;        // with a segmentation
  std::vector<std::pair<std::string, double>> wheel_speeds;
  DesignCounts counts;
  StepStatistics drag_steps, releases;

  // The first of: hard constraints, containment, outside parts, the segmentation's parts.
  DesignVerdict verdict() const;
  // Plain words for a verdict other than kValid ("" for it).
  std::string VerdictMessage() const;
};

DesignReport MakeDesignReport(const Session& session);

}  // namespace cogform
