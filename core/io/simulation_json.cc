#include "io/simulation_json.h"

namespace cogform {

using nlohmann::json;

json SimulationToJson(const SimulationResult& result) {
  json runs = json::array();
  auto events = [](const std::vector<DriverRun::Event>& list) {
    json out = json::array();
    for (const auto& e : list) out.push_back({{"sample", e.sample}, {"what", e.what}});
    return out;
  };
  for (const auto& run : result.runs) {
    json trajectories = json::array();
    for (const auto& t : run.trajectories) {
      json points = json::array();
      for (const auto& p : t.points) points.push_back({p.x(), p.y(), p.z()});
      trajectories.push_back({{"component", t.component}, {"point", t.point}, {"closed", t.is_closed}, {"points", points}});
    }
    json check = {{"worst_clearance", run.worst_clearance_mm},
                  {"sample", run.worst_sample},
                  {"input_rad", run.worst_sample >= 0 ? run.inputs[run.worst_sample] : 0.0},
                  {"between", {run.worst_a, run.worst_b}},
                  {"d_gap", result.d_gap},
                  {"collision_free", run.worst_clearance_mm >= result.d_gap}};
    if (run.worst_containment_sample >= 0)
      check["worst_containment_margin"] = run.worst_containment_margin_mm, check["containment_sample"] = run.worst_containment_sample,
      check["worst_contained_component"] = run.worst_contained;
    json parts = json::array();
    for (const auto& m : run.parts) {
      json poses = json::array();
      for (size_t i = 0; i < m.rotation.size(); ++i) {
        const auto& q = m.rotation[i];
        const auto& h = m.handle[i];
        poses.push_back({q.w(), q.x(), q.y(), q.z(), h.x(), h.y(), h.z()});
      }
      parts.push_back({{"part", m.part},
                       {"carried_by", m.carried_by},
                       {"handle_at_design", {m.handle_at_design.x(), m.handle_at_design.y(), m.handle_at_design.z()}},
                       {"pose_format", "[qw, qx, qy, qz, hx, hy, hz]: x -> q (x - handle_at_design) + h"},
                       {"poses", poses},
                       {"handle_spread_mm", m.handle_spread_mm},
                       {"spread_sample", m.spread_sample},
                       {"spread_handle", m.spread_handle}});
    }
    runs.push_back({{"driver", run.component},
                    {"parts", parts},
                    {"role", run.role},
                    {"samples", run.inputs.size()},
                    {"input_from_rad", run.inputs.front()},
                    {"input_max_rad", *std::max_element(run.inputs.begin(), run.inputs.end())},
                    {"input_min_rad", *std::min_element(run.inputs.begin(), run.inputs.end())},
                    {"lockups", events(run.lockups)},
                    {"branch_changes", events(run.branch_changes)},
                    {"motion_check", check},
                    {"trajectories", trajectories}});
  }
  const DriverRun* worst = result.worst_run >= 0 ? &result.runs[result.worst_run] : nullptr;
  return {{"runs", runs},
          {"worst_clearance", result.worst_clearance_mm},
          {"sample", worst ? worst->worst_sample : -1},
          {"driver", worst ? worst->component : ""},
          {"between", worst ? json::array({worst->worst_a, worst->worst_b}) : json::array()},
          {"d_gap", result.d_gap},
          {"collision_free", result.is_collision_free()},
          {"clearance_measure", "sample balls of each part against the other's proxy, the solver's COLLISION measure"}};
}

}  // namespace cogform
