// simulation.json: per driver, the inputs, the motion check (worst clearance between unconnected
// parts with the sample where it occurs and the d_gap it is held to, the worst containment margin
// of the moved inside parts) and the end-effector trajectories.
#pragma once

#include <nlohmann/json.hpp>

#include "kinematics/forward_simulation.h"

namespace cogform {

nlohmann::json SimulationToJson(const SimulationResult& result);

}  // namespace cogform
