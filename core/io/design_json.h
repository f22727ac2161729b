// design.json: every component's parameters, every constraint with its residual, and a summary
// that proves the result (max hard residual, energy, containment by Embree, timings).
#pragma once

#include <nlohmann/json.hpp>

#include "session/session.h"

namespace cogform {

nlohmann::json DesignToJson(Session& session);
// The state part alone (template, shape placement, fabrication, components, user constraints,
// fixed parameters): what ParseDesignJson reads back, without the residuals and the report.
nlohmann::json DesignStateToJson(const Session& session);
nlohmann::json StepStatistics(const std::vector<StepRecord>& log, const std::string& action_prefix);

}  // namespace cogform
