#include "io/design_reader.h"

#include <cmath>

#include "io/component_ref.h"
#include "io/json_util.h"
#include "util/vec3.h"

namespace cogform {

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
  return ParseDesignJson(JsonField(*parsed, source), t);
}

Result<LoadedDesign> ParseDesignJson(const JsonField& root, const MechanismTemplate& t) {
  if (!root.is_object() || !root["components"].is_array()) return root.Fail("a design has an array \"components\"");
  LoadedDesign out;
  out.design = Design::FromTemplate(t);
  std::vector<char> seen(t.components.size(), 0);
  const JsonField comps = root["components"];
  for (size_t i = 0; i < comps.size(); ++i) {
    const JsonField c = comps[i];
    if (auto ok = c.Object("a component must be an object"); !ok) return ok.error();
    COGFORM_TRY_ASSIGN(const int k, ReadComponentRef(t, c["id"]));
    const std::string& id = t.components[k].id;
    if (seen[k]) return c["id"].Fail("component '" + id + "' appears twice");
    seen[k] = 1;
    const auto& info = KindInfo(t.components[k].kind);
    COGFORM_TRY_ASSIGN(const std::string type, c["type"].String());
    if (type != info.name) return c["type"].Fail("'" + id + "' is a " + info.name + " in the template, not a " + type);
    COGFORM_TRY_ASSIGN(const Eigen::Vector3d x, c["position"].Vector3());
    COGFORM_TRY_ASSIGN(const Eigen::Vector3d d, c["axis"].Vector3());
    if (d.norm() < 1e-9) return c["axis"].Fail("the axis is the zero vector");
    // Written axes are unit already; renormalising them would change their last bits.
    Eigen::Vector3d axis = std::abs(d.norm() - 1) > 1e-12 ? d.normalized() : d;
    ComponentState& s = out.design.parts[k];
    for (int a = 0; a < 3; ++a) s.x[a] = x[a], s.d[a] = axis[a];
    const JsonField params = c["parameters"];
    if (auto ok = params.ObjectIfGiven("expected an object of the part's parameters"); !ok) return ok.error();
    for (size_t p = 0; p < info.scalars.size(); ++p) {
      COGFORM_TRY_ASSIGN(s.s[p], params[info.scalars[p]].Number());
    }
  }
  for (size_t k = 0; k < seen.size(); ++k)
    if (!seen[k]) return root["components"].Fail("component '" + t.components[k].id + "' of the template is missing");
  const bool legacy_phases = !root.contains("axis_frame");
  if (!legacy_phases) {
    COGFORM_TRY_ASSIGN(const std::string frame, root["axis_frame"].String());
    if (frame != kAxisFrameFromDown)
      return root["axis_frame"].Fail(std::string("this build measures phases from \"") + kAxisFrameFromDown + "\", not from \"" + frame + "\"");
  }
  if (legacy_phases)
    for (size_t k = 0; k < t.components.size(); ++k)
      if (HasPhase(t.components[k].kind)) {
        ComponentState& s = out.design.parts[k];
        s.s[slot::kPhase] = PhaseFromTheLegacyFrame(s.d, s.s[slot::kPhase], PhaseNear(t.components[k], s.s[slot::kPhase]));
      }

  const JsonField user = root["user_constraints"];
  if (auto ok = user.ArrayIfGiven("expected an array of {component, target, priority}"); !ok) return ok.error();
  for (size_t i = 0; i < user.size(); ++i) {
    const JsonField u_json = user[i];
    if (auto ok = u_json.Object("a user constraint is {\"component\": ID, \"target\": [x, y, z]}"); !ok) return ok.error();
    UserConstraint u;
    COGFORM_TRY_ASSIGN(u.component, ReadComponentRef(t, u_json["component"]));
    COGFORM_TRY_ASSIGN(u.target, u_json["target"].Vector3());
    COGFORM_TRY_ASSIGN(u.priority, u_json["priority"].NumberOr(1.0));
    if (u.priority <= 0) return u_json["priority"].Fail("must be positive");
    out.design.user.push_back(u);
  }
  const JsonField shape = root["shape"];
  if (auto ok = shape.ObjectIfGiven("expected an object with the shape's scale, translation and rotation"); !ok) return ok.error();
  if (shape.contains("scale") && shape.contains("translation")) {
    COGFORM_TRY_ASSIGN(out.scale, shape["scale"].Number());
    COGFORM_TRY_ASSIGN(out.translation, shape["translation"].Vector3());
    out.has_placement = true;
    if (shape.contains("rotation")) {
      const JsonField rot = shape["rotation"];
      if (!rot.is_array() || rot.size() != 3) return rot.Fail("expected 3 rows of 3 numbers");
      for (size_t row = 0; row < 3; ++row) {
        COGFORM_TRY_ASSIGN(const Eigen::Vector3d v, rot[row].Vector3());
        out.rotation.row(static_cast<int>(row)) = v.transpose();
      }
    }
  }
  const JsonField fixed = root["fixed_parameters"];
  if (auto ok = fixed.ArrayIfGiven("expected an array of {component, param, value}"); !ok) return ok.error();
  for (size_t i = 0; i < fixed.size(); ++i) {
    const JsonField f = fixed[i];
    if (auto ok = f.Object("a fixed parameter is {\"component\": ID, \"param\": NAME, \"value\": NUMBER}"); !ok) return ok.error();
    COGFORM_TRY_ASSIGN(const int k, ReadComponentRef(t, f["component"]));
    COGFORM_TRY_ASSIGN(const int slot, ReadScalarSlot(t.components[k].kind, f["param"]));
    COGFORM_TRY_ASSIGN(double value, f["value"].Number());
    if (legacy_phases && HasPhase(t.components[k].kind) && slot == slot::kPhase)
      value = PhaseFromTheLegacyFrame(out.design.parts[k].d, value, PhaseNear(t.components[k], value));
    out.fixed.push_back({k, slot, value});
  }
  return out;
}

Result<LoadedDesign> LoadDesign(const std::string& path, const MechanismTemplate& t) {
  auto text = ReadTextFile(path, "the design");
  if (!text) return text.error();
  return ParseDesign(*text, path, t);
}

}  // namespace cogform
