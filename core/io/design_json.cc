#include "io/design_json.h"

#include "constraints/expand_template.h"
#include "geometry/part_containment.h"
#include "io/shape_edit_json.h"
#include "util/statistics.h"

#include <algorithm>
#include <set>

namespace cogform {

using nlohmann::json;

namespace {
json Vec(const double* v) { return json::array({v[0], v[1], v[2]}); }

json ViolationNames(const std::vector<Violation>& violated) {
  json out = json::array();
  for (const auto& v : violated) out.push_back(Describe(v));
  return out;
}
}  // namespace

json StepStatistics(const std::vector<StepRecord>& log, const std::string& prefix) {
  std::vector<double> ms;
  int iterations = 0, halvings = 0, rejected = 0;
  for (const auto& s : log) {
    if (s.action.rfind(prefix, 0) != 0) continue;
    ms.push_back(s.report.milliseconds);
    iterations += s.report.iterations;
    halvings += s.report.halvings;
    rejected += !s.report.is_accepted;
  }
  json j;
  j["count"] = ms.size();
  j["median_ms"] = Median(ms);
  j["min_ms"] = ms.empty() ? 0 : *std::min_element(ms.begin(), ms.end());
  j["max_ms"] = ms.empty() ? 0 : *std::max_element(ms.begin(), ms.end());
  j["iterations"] = iterations;
  j["halvings"] = halvings;
  j["rejected"] = rejected;
  return j;
}

json DesignStateToJson(const Session& session) {
  const MechanismTemplate& t = session.mechanism();
  const Design& d = session.design();
  json root;
  root["template"] = t.name;
  root["template_file"] = t.source;
  root["shape"] = {{"file", session.shape().source},
                   {"scale", session.shape().scale},
                   {"translation", {session.shape().translation.x(), session.shape().translation.y(), session.shape().translation.z()}},
                   {"rotation", {{session.shape().rotation(0, 0), session.shape().rotation(0, 1), session.shape().rotation(0, 2)},
                                 {session.shape().rotation(1, 0), session.shape().rotation(1, 1), session.shape().rotation(1, 2)},
                                 {session.shape().rotation(2, 0), session.shape().rotation(2, 1), session.shape().rotation(2, 2)}}},
                   {"triangles", session.shape().mesh.triangles.size()},
                   {"edit", ShapeEditToJson(session.shape_edit())}};
  root["fabrication"] = {{"shell_thickness", t.fabrication.shell_thickness}, {"min_gap", t.fabrication.min_gap},
                         {"min_teeth", t.fabrication.min_teeth}, {"gear_module", t.fabrication.gear_module}};
  json comps = json::array();
  for (size_t i = 0; i < t.components.size(); ++i) {
    const auto& c = t.components[i];
    json j = {{"id", c.id}, {"type", KindInfo(c.kind).name}, {"position", Vec(d.parts[i].x)},
              {"axis", Vec(d.parts[i].d)}, {"inside", c.is_inside}};
    json params = json::object();
    const auto& names = KindInfo(c.kind).scalars;
    for (size_t k = 0; k < names.size(); ++k) params[names[k]] = d.parts[i].s[k];
    j["parameters"] = params;
    comps.push_back(j);
  }
  root["components"] = comps;

  json user = json::array();
  for (const auto& u : d.user)
    user.push_back({{"component", t.components[u.component].id}, {"target", {u.target.x(), u.target.y(), u.target.z()}},
                    {"priority", u.priority}});
  root["user_constraints"] = user;
  json fixed = json::array();
  for (const auto& f : session.solver().fixed_scalars())
    fixed.push_back({{"component", t.components[f.component].id},
                     {"param", KindInfo(t.components[f.component].kind).scalars[f.slot]},
                     {"value", f.value}});
  root["fixed_parameters"] = fixed;
  return root;
}

json DesignToJson(Session& session) {
  const MechanismTemplate& t = session.mechanism();
  json root = DesignStateToJson(session);

  json constraints = json::array();
  double max_hard = 0;
  int counts[5] = {0, 0, 0, 0, 0};
  // Components the solver keeps inside the shape: the inside ones, and with a segmentation the
  // handles held in their part's solid.
  std::set<int> contained;
  for (const auto& v : session.solver().Evaluate()) {
    json ids = json::array();
    for (int c : v.term->components) ids.push_back(t.components[c].id);
    constraints.push_back({{"name", v.term->name}, {"kind", CategoryName(v.term->category)},
                           {"functor", v.term->functor}, {"components", ids}, {"hard", v.term->is_hard},
                           {"residual", v.max_abs_residual}});
    if (v.term->is_hard) max_hard = std::max(max_hard, v.max_abs_residual);
    counts[static_cast<int>(v.term->category)]++;
    if (v.term->functor == "containment") contained.insert(v.term->components[0]);
  }
  root["constraints"] = constraints;

  ContainmentCheck check = session.VerifyContainment();
  json margins = json::object();
  for (auto& [id, m] : check.margins) margins[id] = m;
  json speeds = json::object();
  for (auto& [id, v] : session.WheelSpeeds()) speeds[id] = v;
  json steps = json::array();
  for (const auto& s : session.log())
    steps.push_back({{"action", s.action}, {"accepted", s.report.is_accepted}, {"ms", s.report.milliseconds},
                     {"iterations", s.report.iterations}, {"halvings", s.report.halvings},
                     {"max_hard_residual", s.report.max_hard_residual}, {"message", s.report.message},
                     {"violated", ViolationNames(s.report.violated)}});
  const auto& mech_terms = session.solver().hard_terms();
  int mech = 0, func = 0;
  for (const auto& term : mech_terms) (term.category == ConstraintCategory::kMechanical ? mech : func)++;
  int connections = static_cast<int>(t.connections.size()), functionals = static_cast<int>(t.functionals.size());
  root["summary"] = {
      {"max_hard_residual", max_hard},
      {"energy", session.solver().Energy()},
      {"containment_energy", session.solver().ContainmentEnergy()},
      {"containment_ok", check.is_ok},
      {"min_containment_margin", check.min_margin_mm},
      {"worst_contained_component", check.worst_component},
      {"containment_margins", margins},
      {"containment_checked_by", "embree exact signed distance"},
      {"wheel_speeds_mm_per_driver_rad", speeds},
      {"counts", {{"components", t.components.size()}, {"connections", connections},
                  {"handles_on_pins", HandlesOnPins(t).size()}, {"functional_specs", functionals},
                  {"containment_components", contained.size()}, {"mechanical_terms", mech}, {"functional_terms", func},
                  {"collision_pairs", counts[static_cast<int>(ConstraintCategory::kCollision)]}}},
      {"drag_steps", StepStatistics(session.log(), "drag")},
      {"releases", StepStatistics(session.log(), "release")},
      {"steps", steps}};
  if (HasOutsideParts(t)) {
    ContainmentCheck out = session.VerifyOutside();
    json list = json::object();
    for (auto& [id, m] : out.margins) list[id] = m;
    root["summary"]["outside"] = {{"ok", out.is_ok}, {"min_margin", out.min_margin_mm}, {"worst", out.worst_component},
                                  {"margins", list}};
  }
  if (const ShapeSegmentation* seg = session.segmentation()) {
    PartContainmentCheck parts = CheckPartContainment(t, session.shape(), *seg, session.design());
    json list = json::array();
    for (const auto& c : parts.components)
      list.push_back({{"component", c.component}, {"part", c.part}, {"samples", c.samples}, {"outside_shape", c.outside_shape},
                      {"in_other_part", c.in_other_part}, {"other_part", c.other_part}});
    json names = json::array();
    for (const auto& p : seg->parts) names.push_back({{"name", p.name}, {"faces", p.faces}, {"handles", p.handles.size()}});
    root["summary"]["part_containment"] = {{"ok", parts.is_ok}, {"message", parts.message}, {"parts", names}, {"components", list}};
  }
  return root;
}

}  // namespace cogform
