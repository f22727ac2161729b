#include "io/design_json.h"

#include "io/design_reader.h"
#include "io/shape_edit_json.h"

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

json StepStatisticsToJson(const StepStatistics& s) {
  return {{"count", s.count},         {"median_ms", s.median_ms}, {"min_ms", s.min_ms},  {"max_ms", s.max_ms},
          {"iterations", s.iterations}, {"halvings", s.halvings},   {"rejected", s.rejected},
          {"median_parts_solved", s.median_parts_solved}};
}

json DesignStateToJson(const Session& session) {
  const MechanismTemplate& t = session.mechanism();
  const Design& d = session.design();
  json root;
  root["template"] = t.name;
  root["template_file"] = t.source;
  root["axis_frame"] = kAxisFrameFromDown;  // what the phases are measured from (FORMAT.md)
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

json DesignToJson(const Session& session, const DesignReport& report) {
  const MechanismTemplate& t = session.mechanism();
  json root = DesignStateToJson(session);
  json constraints = json::array();
  for (const auto& term : report.terms) {
    json ids = json::array();
    for (int c : term.components) ids.push_back(t.components[c].id);
    constraints.push_back({{"name", term.name}, {"kind", CategoryName(term.category)}, {"functor", term.functor},
                           {"components", ids}, {"hard", term.is_hard}, {"residual", term.residual}});
  }
  root["constraints"] = constraints;
  const ContainmentCheck& check = report.containment;
  json margins = json::object();
  for (auto& [id, m] : check.margins) margins[id] = m;
  json speeds = json::object();
  for (auto& [id, v] : report.wheel_speeds) speeds[id] = v;
  json steps = json::array();
  for (const auto& s : session.log())
    steps.push_back({{"action", s.action}, {"accepted", s.report.accepted()}, {"ms", s.report.milliseconds},
                     {"iterations", s.report.iterations}, {"halvings", s.report.halvings},
                     {"max_hard_residual", s.report.max_hard_residual}, {"message", s.report.message},
                     {"violated", ViolationNames(s.report.violated)}});
  const DesignCounts& n = report.counts;
  root["summary"] = {
      {"max_hard_residual", report.max_hard_residual},
      {"energy", report.energy},
      {"containment_energy", report.containment_energy},
      {"containment_ok", check.is_ok},
      {"min_containment_margin", check.min_margin_mm},
      {"worst_contained_component", check.worst_component},
      {"containment_margins", margins},
      {"containment_checked_by", "embree exact signed distance"},
      {"wheel_speeds_mm_per_driver_rad", speeds},
      {"counts", {{"components", n.components}, {"connections", n.connections},
                  {"handles_on_pins", n.handles_on_pins}, {"functional_specs", n.functional_specs},
                  {"containment_components", n.containment_components}, {"mechanical_terms", n.mechanical_terms},
                  {"functional_terms", n.functional_terms}, {"collision_pairs", n.collision_pairs}}},
      {"drag_steps", StepStatisticsToJson(report.drag_steps)},
      {"releases", StepStatisticsToJson(report.releases)},
      {"steps", steps}};
  if (report.outside) {
    const ContainmentCheck& out = *report.outside;
    json list = json::object();
    for (auto& [id, m] : out.margins) list[id] = m;
    root["summary"]["outside"] = {{"ok", out.is_ok}, {"min_margin", out.min_margin_mm}, {"worst", out.worst_component},
                                  {"margins", list}};
  }
  if (report.parts) {
    const ShapeSegmentation& seg = *session.segmentation();
    json list = json::array();
    for (const auto& c : report.parts->components)
      list.push_back({{"component", c.component}, {"part", c.part}, {"samples", c.samples}, {"outside_shape", c.outside_shape},
                      {"in_other_part", c.in_other_part}, {"other_part", c.other_part}});
    json names = json::array();
    for (const auto& p : seg.parts) names.push_back({{"name", p.name}, {"faces", p.faces}, {"handles", p.handles.size()}});
    root["summary"]["part_containment"] = {{"ok", report.parts->is_ok}, {"message", report.parts->message}, {"parts", names},
                                           {"components", list}};
  }
  return root;
}

json DesignToJson(const Session& session) { return DesignToJson(session, MakeDesignReport(session)); }

}  // namespace cogform
