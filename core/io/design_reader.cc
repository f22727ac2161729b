#include "io/design_reader.h"

#include <cmath>

#include "io/component_ref.h"
#include "util/vec3.h"

namespace cogform {

using nlohmann::json;

namespace {

// A phase of a design written before the axis frame was taken from down: it was measured in
// PerpendicularFrame, where today's phase 0 lies at PhaseOffset. The same direction today, as the
// whole turn nearest `near` (the middle of the phase's bounds, so that a phase the template fixes
// reads as its bound).
double PhaseFromTheLegacyFrame(const double d[3], double phase, double near) {
  return near + std::remainder(phase - PhaseOffset(d) - near, 2 * M_PI);
}

// Where a converted phase should land among its whole turns: its bounds' middle, or itself.
double PhaseNear(const ComponentSpec& c, double phase) {
  const ScalarBound& b = c.bounds[slot::kPhase];
  return b.lo > -1e299 && b.hi < 1e299 ? 0.5 * (b.lo + b.hi) : phase;  // unbounded: +-1e300
}

}  // namespace

Result<LoadedDesign> ParseDesign(const std::string& text, const std::string& source, const MechanismTemplate& t) {
  auto parsed = ParseJsonText(text, source);
  if (!parsed) return parsed.error();
  return ParseDesignJson(*parsed, source, t);
}

Result<LoadedDesign> ParseDesignJson(const json& root, const std::string& source, const MechanismTemplate& t) {
  JsonReader r(source);
  if (!root.is_object() || !root.contains("components") || !root["components"].is_array())
    return r.Fail("$", "a design has an array \"components\"");
  LoadedDesign out;
  out.design = Design::FromTemplate(t);
  std::vector<char> seen(t.components.size(), 0);
  const json& comps = root["components"];
  for (size_t i = 0; i < comps.size(); ++i) {
    std::string path = "components[" + std::to_string(i) + "]";
    const json& c = comps[i];
    if (!c.is_object()) return r.Fail(path, "a component must be an object");
    auto ref = ReadComponentRef(r, t, c.value("id", json()), path + ".id");
    if (!ref) return ref.error();
    int k = *ref;
    const std::string& id = t.components[k].id;
    if (seen[k]) return r.Fail(path + ".id", "component '" + id + "' appears twice");
    seen[k] = 1;
    const auto& info = KindInfo(t.components[k].kind);
    auto type = r.String(c.value("type", json()), path + ".type");
    if (!type) return type.error();
    if (*type != info.name)
      return r.Fail(path + ".type", "'" + id + "' is a " + info.name + " in the template, not a " + *type);
    auto x = r.Vector3(c.value("position", json()), path + ".position");
    if (!x) return x.error();
    auto d = r.Vector3(c.value("axis", json()), path + ".axis");
    if (!d) return d.error();
    if (d->norm() < 1e-9) return r.Fail(path + ".axis", "the axis is the zero vector");
    // Written axes are unit already; renormalising them would change their last bits.
    Eigen::Vector3d axis = std::abs(d->norm() - 1) > 1e-12 ? d->normalized() : *d;
    ComponentState& s = out.design.parts[k];
    for (int a = 0; a < 3; ++a) s.x[a] = (*x)[a], s.d[a] = axis[a];
    const json& params = c.value("parameters", json::object());
    for (size_t p = 0; p < info.scalars.size(); ++p) {
      auto v = r.Number(params.value(info.scalars[p], json()), path + ".parameters." + info.scalars[p]);
      if (!v) return v.error();
      s.s[p] = *v;
    }
  }
  for (size_t k = 0; k < seen.size(); ++k)
    if (!seen[k]) return r.Fail("components", "component '" + t.components[k].id + "' of the template is missing");
  const bool legacy_phases = !root.contains("axis_frame");
  if (!legacy_phases) {
    auto frame = r.String(root["axis_frame"], "axis_frame");
    if (!frame) return frame.error();
    if (*frame != kAxisFrameFromDown)
      return r.Fail("axis_frame", std::string("this build measures phases from \"") + kAxisFrameFromDown + "\", not from \"" + *frame + "\"");
  }
  if (legacy_phases)
    for (size_t k = 0; k < t.components.size(); ++k)
      if (HasPhase(t.components[k].kind)) {
        ComponentState& s = out.design.parts[k];
        s.s[slot::kPhase] = PhaseFromTheLegacyFrame(s.d, s.s[slot::kPhase], PhaseNear(t.components[k], s.s[slot::kPhase]));
      }

  const json& user = root.value("user_constraints", json::array());
  for (size_t i = 0; i < user.size(); ++i) {
    std::string path = "user_constraints[" + std::to_string(i) + "]";
    auto component = ReadComponentRef(r, t, user[i].value("component", json()), path + ".component");
    if (!component) return component.error();
    UserConstraint u;
    u.component = *component;
    auto target = r.Vector3(user[i].value("target", json()), path + ".target");
    if (!target) return target.error();
    u.target = *target;
    auto priority = r.Number(user[i].value("priority", json(1.0)), path + ".priority");
    if (!priority) return priority.error();
    if (*priority <= 0) return r.Fail(path + ".priority", "must be positive");
    u.priority = *priority;
    out.design.user.push_back(u);
  }
  const json& shape = root.value("shape", json::object());
  if (shape.contains("scale") && shape.contains("translation")) {
    auto scale = r.Number(shape["scale"], "shape.scale");
    if (!scale) return scale.error();
    auto t = r.Vector3(shape["translation"], "shape.translation");
    if (!t) return t.error();
    out.has_placement = true;
    out.scale = *scale;
    out.translation = *t;
    if (shape.contains("rotation")) {
      const json& rot = shape["rotation"];
      if (!rot.is_array() || rot.size() != 3) return r.Fail("shape.rotation", "expected 3 rows of 3 numbers");
      for (int row = 0; row < 3; ++row) {
        auto v = r.Vector3(rot[row], "shape.rotation[" + std::to_string(row) + "]");
        if (!v) return v.error();
        out.rotation.row(row) = v->transpose();
      }
    }
  }
  const json& fixed = root.value("fixed_parameters", json::array());
  for (size_t i = 0; i < fixed.size(); ++i) {
    std::string path = "fixed_parameters[" + std::to_string(i) + "]";
    auto k = ReadComponentRef(r, t, fixed[i].value("component", json()), path + ".component");
    if (!k) return k.error();
    auto slot = ReadScalarSlot(r, t.components[*k].kind, fixed[i].value("param", json()), path + ".param");
    if (!slot) return slot.error();
    auto v = r.Number(fixed[i].value("value", json()), path + ".value");
    if (!v) return v.error();
    double value = *v;
    if (legacy_phases && HasPhase(t.components[*k].kind) && *slot == slot::kPhase)
      value = PhaseFromTheLegacyFrame(out.design.parts[*k].d, value, PhaseNear(t.components[*k], value));
    out.fixed.push_back({*k, *slot, value});
  }
  return out;
}

Result<LoadedDesign> LoadDesign(const std::string& path, const MechanismTemplate& t) {
  auto text = ReadTextFile(path, "the design");
  if (!text) return text.error();
  return ParseDesign(*text, path, t);
}

}  // namespace cogform
