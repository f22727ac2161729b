// design.json: every component's parameters, every constraint with its residual, and a summary
// that proves the result (max hard residual, energy, containment by Embree, timings).
#pragma once

#include <nlohmann/json.hpp>

#include "session/design_report.h"
#include "session/session.h"

namespace cogform {

// The report serialised with the state; the report is made once by whoever needs its verdict.
nlohmann::json DesignToJson(const Session& session, const DesignReport& report);
nlohmann::json DesignToJson(const Session& session);  // makes the report itself
// The state part alone (template, shape placement, fabrication, components, user constraints,
// fixed parameters): what ParseDesignJson reads back, without the residuals and the report.
nlohmann::json DesignStateToJson(const Session& session);
nlohmann::json StepStatisticsToJson(const StepStatistics& statistics);

}  // namespace cogform
