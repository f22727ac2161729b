#include "io/template_json.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>

#include "geometry/surface_samples.h"
#include "io/json_field.h"
#include "io/json_util.h"
#include "model/connection_catalogue.h"

namespace cogform {
namespace {

Result<int> ComponentRef(const MechanismTemplate& t, const JsonField& j) {
  COGFORM_TRY_ASSIGN(const std::string id, j.String());
  int i = t.IndexOf(id);
  if (i < 0) return j.Fail("no component has id '" + id + "'");
  return i;
}

// A bound's end given as a share of the shape, "45% height" (height, length or width), or as
// {"max": [32, "45% height"]} / {"min": [...]}: the larger or smaller of a number (mm, left in mm)
// and a share. A plain number gives an unset share and leaves mm alone.
Result<ShapeShare> ParseShapeShare(const JsonField& j, double* mm) {
  ShapeShare share;
  auto parse_text = [&](const std::string& text, const JsonField& at) -> Status {
    const char* p = text.c_str();
    char* end = nullptr;
    double percent = std::strtod(p, &end);
    std::string rest = end == p ? text : std::string(end);
    auto trim = [](std::string t) {
      size_t a = t.find_first_not_of(' '), b = t.find_last_not_of(' ');
      return a == std::string::npos ? std::string() : t.substr(a, b - a + 1);
    };
    rest = trim(rest);
    const std::string what = "expected a number (mm) or a share of the shape such as \"45% height\" (height, length or width), not " +
                             QuoteJson(at.raw());
    if (end == p || !std::isfinite(percent) || percent <= 0 || percent > 1000 || rest.empty() || rest[0] != '%')
      return at.Fail(what);
    rest = trim(rest.substr(1));
    if (rest == "height") share.extent = 'z';
    else if (rest == "length") share.extent = 'x';
    else if (rest == "width") share.extent = 'y';
    else return at.Fail(what);
    share.fraction = percent / 100;
    return Ok{};
  };
  if (j.is_number()) {
    COGFORM_TRY_ASSIGN(*mm, j.Number());
    return share;
  }
  if (j.is_string()) {
    auto s = parse_text(j.raw().get<std::string>(), j);
    if (!s) return s.error();
    return share;
  }
  const char* how = "expected a number (mm), a share of the shape (\"45% height\") or {\"max\": [MM, SHARE]} / {\"min\": [MM, SHARE]}";
  if (!j.is_object() || j.size() != 1 || !(j.contains("max") || j.contains("min"))) return j.Fail(how);
  const bool larger = j.contains("max");
  const JsonField pair = j[larger ? "max" : "min"];
  const char* pair_how = "expected [MM, SHARE]: a number and a share such as \"45% height\"";
  if (!pair.is_array() || pair.size() != 2) return pair.Fail(pair_how);
  const size_t number = pair[0].is_number() ? 0 : 1;
  if (!pair[number].is_number() || !pair[1 - number].is_string()) return pair.Fail(pair_how);
  COGFORM_TRY_ASSIGN(*mm, pair[number].Number());
  auto s = parse_text(pair[1 - number].raw().get<std::string>(), pair[1 - number]);
  if (!s) return s.error();
  share.combine = larger ? '>' : '<';
  return share;
}

Result<ComponentSpec> ParseComponent(const JsonField& j) {
  if (auto ok = j.Object("a component must be an object"); !ok) return ok.error();
  ComponentSpec c;
  c.json_path = j.path();
  COGFORM_TRY_ASSIGN(c.id, j["id"].String());
  if (c.id.empty()) return j["id"].Fail("the id is empty");
  COGFORM_TRY_ASSIGN(const std::string type, j["type"].String());
  auto kind = KindFromName(type);
  if (!kind) {
    std::string known;
    for (const auto& k : AllKinds()) known += std::string(known.empty() ? "" : ", ") + k.name;
    return j["type"].Fail("unknown component type '" + type + "' (known: " + known + ")");
  }
  c.kind = *kind;
  COGFORM_TRY_ASSIGN(c.position, j["position"].Vector3());
  COGFORM_TRY_ASSIGN(c.axis, j["axis"].Vector3());
  if (c.axis.norm() < 1e-9) return j["axis"].Fail("the axis is the zero vector");
  c.axis.normalize();
  const auto& info = KindInfo(c.kind);
  for (size_t s = 0; s < info.scalars.size(); ++s) {
    COGFORM_TRY_ASSIGN(c.scalars[s], j[info.scalars[s]].Number());
  }
  if (j.contains("bounds")) {
    const JsonField b = j["bounds"];
    if (auto ok = b.Object("expected an object of [lo, hi] pairs"); !ok) return ok.error();
    for (const auto& [name, pair] : b.Members()) {
      int s = ScalarSlot(c.kind, name);
      if (s < 0) return pair.Fail("a " + type + " has no parameter '" + name + "'");
      if (!pair.is_array() || pair.size() != 2) return pair.Fail("expected [lo, hi]");
      ScalarBound bound;
      COGFORM_TRY_ASSIGN(bound.lo_share, ParseShapeShare(pair[0], &bound.lo));
      COGFORM_TRY_ASSIGN(bound.hi_share, ParseShapeShare(pair[1], &bound.hi));
      if (bound.lo_share.is_set() && !bound.lo_share.combine) bound.lo = -1e300;
      if (bound.hi_share.is_set() && !bound.hi_share.combine) bound.hi = 1e300;
      if (bound.lo > bound.hi) return pair.Fail("lower bound above upper bound");
      // A share of the shape is checked when the shape is known (ResolveShapeBounds).
      if (!bound.is_relative() && (c.scalars[s] < bound.lo || c.scalars[s] > bound.hi))
        return pair.Fail("the value " + std::to_string(c.scalars[s]) + " lies outside its bounds");
      if (bound.lo_share.is_set() && bound.hi_share.is_set() && bound.lo_share.extent == bound.hi_share.extent &&
          bound.lo_share.fraction > bound.hi_share.fraction)
        return pair.Fail("lower bound above upper bound");
      c.bounds[s] = bound;
    }
  }
  for (const auto& [key, value] : j.Members()) {
    static const std::set<std::string> common = {"id", "type", "position", "axis", "bounds", "inside", "outside", "note"};
    bool known = common.count(key) > 0;
    for (const char* s : info.scalars) known |= key == s;
    if (!known) return value.Fail("a " + type + " has no parameter '" + key + "'");
  }
  COGFORM_TRY_ASSIGN(c.is_inside, j["inside"].BoolOr(c.is_inside));
  COGFORM_TRY_ASSIGN(c.is_outside, j["outside"].BoolOr(c.is_outside));
  if (c.is_outside && c.is_inside) return j["outside"].Fail("a part cannot be both inside and outside the shape");
  if (c.is_outside && !HasOutsideSamples(c.kind))
    return j["outside"].Fail("only wide parts (wheels, propellers, gears, disks, boards) can be kept outside, not a " + type);
  return c;
}

}  // namespace

Result<FabricationParameters> ParseFabrication(const JsonField& f, FabricationParameters out) {
  if (auto ok = f.Object("expected an object"); !ok) return ok.error();
  for (auto [key, value] : {std::pair{"shell_thickness", &out.shell_thickness}, std::pair{"min_gap", &out.min_gap},
                            std::pair{"min_teeth", &out.min_teeth}, std::pair{"gear_module", &out.gear_module}}) {
    COGFORM_TRY_ASSIGN(*value, f[key].NumberOr(*value));
  }
  if (auto problem = CheckFabrication(out)) return f[problem->key].Fail(problem->name + " " + problem->why);
  return out;
}

Result<MechanismTemplate> ParseTemplate(const std::string& text, const std::string& source) {
  auto parsed = ParseJsonText(text, source);
  if (!parsed) return parsed.error();
  const JsonField root(*parsed, source);
  MechanismTemplate t;
  t.source = source;
  if (auto ok = root.Object("a template must be a JSON object"); !ok) return ok.error();
  COGFORM_TRY_ASSIGN(t.name, root["name"].StringOr("unnamed"));

  if (root.contains("fabrication")) {
    COGFORM_TRY_ASSIGN(t.fabrication, ParseFabrication(root["fabrication"], t.fabrication));
  }

  const JsonField comps = root["components"];
  if (!comps.is_array() || comps.size() == 0) return comps.Fail("expected a non-empty array of components");
  // The solver makes collision terms only for pairs within reach, but the motion check and the
  // fit still look at every part (and 20,000 parts are 200M unconnected pairs to count).
  constexpr size_t kMaxComponents = 20000;
  if (comps.size() > kMaxComponents)
    return comps.Fail("has " + std::to_string(comps.size()) + " components; a template may have at most " +
                      std::to_string(kMaxComponents));
  for (size_t i = 0; i < comps.size(); ++i) {
    COGFORM_TRY_ASSIGN(ComponentSpec c, ParseComponent(comps[i]));
    if (t.IndexOf(c.id) >= 0) return comps[i]["id"].Fail("duplicate id '" + c.id + "'");
    t.components.push_back(c);
  }
  int grounds = 0;
  for (const auto& c : t.components) grounds += c.kind == ComponentKind::kGroundPlane;
  if (grounds > 1) return comps.Fail("more than one ground_plane");

  const JsonField conns = root["connections"];
  if (auto ok = conns.ArrayIfGiven("expected an array"); !ok) return ok.error();
  for (size_t i = 0; i < conns.size(); ++i) {
    const JsonField cj = conns[i];
    if (auto ok = cj.Object("a connection must be an object"); !ok) return ok.error();
    Connection c;
    c.json_path = cj.path();
    COGFORM_TRY_ASSIGN(const std::string type, cj["type"].String());
    if (type == "FIX") c.type = ConnectionType::kFix;
    else if (type == "SLIDE") c.type = ConnectionType::kSlide;
    else if (type == "TOUCH") c.type = ConnectionType::kTouch;
    else if (type == "PARALLEL") c.type = ConnectionType::kParallel;
    else if (type == "COLLISION") return cj["type"].Fail("COLLISION is the default between unconnected parts: leave the pair unconnected");
    else return cj["type"].Fail("unknown connection type '" + type + "' (FIX, SLIDE, TOUCH or PARALLEL)");
    COGFORM_TRY_ASSIGN(c.a, ComponentRef(t, cj["a"]));
    COGFORM_TRY_ASSIGN(c.b, ComponentRef(t, cj["b"]));
    if (c.a == c.b) return cj.Fail("a component cannot connect to itself");
    if (cj.contains("at")) {
      COGFORM_TRY_ASSIGN(c.at, cj["at"].String());
    }
    std::string problem = ConnectionProblem(c.type, t.components[c.a].kind, t.components[c.b].kind, c.at);
    if (!problem.empty()) return cj.Fail(problem);
    t.connections.push_back(c);
  }

  const JsonField funcs = root["functional"];
  if (auto ok = funcs.ArrayIfGiven("expected an array"); !ok) return ok.error();
  for (size_t i = 0; i < funcs.size(); ++i) {
    const JsonField fj = funcs[i];
    if (auto ok = fj.Object("a functional constraint must be an object"); !ok) return ok.error();
    FunctionalSpec f;
    f.json_path = fj.path();
    COGFORM_TRY_ASSIGN(const std::string type, fj["type"].String());
    auto refs = [&](std::initializer_list<const char*> keys) -> Status {
      for (const char* k : keys) {
        COGFORM_TRY_ASSIGN(const int idx, ComponentRef(t, fj[k]));
        f.parts.push_back(idx);
      }
      return Ok{};
    };
    Status s = Ok{};
    if (type == "parallel" || type == "perpendicular" || type == "coaxial") {
      f.type = type == "parallel" ? FunctionalType::kParallel
               : type == "perpendicular" ? FunctionalType::kPerpendicular : FunctionalType::kCoaxial;
      s = refs({"a", "b"});
      if (s && type == "coaxial")
        for (int p : f.parts)
          if (t.components[p].kind != ComponentKind::kAxle) s = fj.Fail("coaxial relates two axles");
    } else if (type == "midplane") {
      f.type = FunctionalType::kMidplane;
      s = refs({"part", "a", "b"});
    } else if (type == "equal") {
      f.type = FunctionalType::kEqualScalar;
      s = refs({"a", "b"});
      if (!s) return s.error();
      COGFORM_TRY_ASSIGN(const std::string scalar, fj["scalar"].String());
      for (int k = 0; k < 2; ++k) {
        const ComponentSpec& c = t.components[f.parts[k]];
        int slot = ScalarSlot(c.kind, scalar);
        if (slot < 0) return fj["scalar"].Fail("'" + c.id + "' (" + KindInfo(c.kind).name + ") has no scalar '" + scalar + "'");
        if (k == 1 && slot != f.slot)
          return fj["scalar"].Fail("'" + scalar + "' means different things for '" + t.components[f.parts[0]].id + "' and '" + c.id + "'");
        f.slot = slot;
      }
    } else if (type == "proportional") {
      // Every listed scalar of every listed part keeps its ratio to the others at the template's
      // values: the group scales as one.
      f.type = FunctionalType::kProportional;
      const JsonField parts = fj["parts"], scalars = fj["scalars"];
      if (!parts.is_array() || parts.size() < 2) return parts.Fail("expected an array of at least two component ids");
      if (!scalars.is_array() || scalars.size() == 0)
        return scalars.Fail("expected a non-empty array of scalar names (\"length\", \"crank_radius\", ...)");
      std::vector<std::string> names;
      for (size_t k = 0; k < scalars.size(); ++k) {
        COGFORM_TRY_ASSIGN(const std::string name, scalars[k].String());
        names.push_back(name);
      }
      for (size_t k = 0; k < parts.size(); ++k) {
        const JsonField part = parts[k];
        COGFORM_TRY_ASSIGN(const int idx, ComponentRef(t, part));
        if (std::find(f.parts.begin(), f.parts.end(), idx) != f.parts.end())
          return part.Fail("'" + t.components[idx].id + "' is listed twice");
        const ComponentSpec& c = t.components[idx];
        bool any = false;
        for (const std::string& name : names) {
          int slot = ScalarSlot(c.kind, name);
          if (slot < 0) continue;
          any = true;
          const double v = c.scalars[slot];
          if (!(std::abs(v) > 1e-9)) return part.Fail("'" + c.id + "''s " + name + " is 0: a ratio to it means nothing");
          if (c.bounds[slot].is_fixed())
            return part.Fail("'" + c.id + "''s " + name + " is fixed by its bounds, so the group could not scale at all: give it a range (" +
                             c.json_path + ".bounds." + name + ")");
          f.parts.push_back(idx);
          f.slots.push_back(slot);
          f.values.push_back(v);
        }
        if (!any) return part.Fail("'" + c.id + "' (" + KindInfo(c.kind).name + ") has none of the listed scalars");
      }
      // Distances between parts that scale with the group: a linkage's ground links.
      const JsonField pairs = fj["axis_distances"];
      if (auto ok = pairs.ArrayIfGiven("expected an array of [axis part, other part] pairs"); !ok) return ok.error();
      for (size_t k = 0; k < pairs.size(); ++k) {
        const JsonField pair = pairs[k];
        if (!pair.is_array() || pair.size() != 2) return pair.Fail("expected [axis part, other part]");
        COGFORM_TRY_ASSIGN(const int a, ComponentRef(t, pair[0]));
        COGFORM_TRY_ASSIGN(const int b, ComponentRef(t, pair[1]));
        const Eigen::Vector3d q = t.components[b].position - t.components[a].position;
        const Eigen::Vector3d d = t.components[a].axis.normalized();
        const double distance = (q - q.dot(d) * d).norm();
        if (!(distance > 1e-6))
          return pair.Fail("'" + t.components[b].id + "' lies on '" + t.components[a].id + "''s axis: a ratio to that distance means nothing");
        f.axis_pairs.push_back({a, b});
        f.axis_values.push_back(distance);
      }
    } else if (type == "equal_linear_speed") {
      f.type = FunctionalType::kEqualLinearSpeed;
      const JsonField wheels = fj["wheels"];
      if (!wheels.is_array() || wheels.size() == 0) return wheels.Fail("expected a non-empty array of wheel ids");
      for (size_t k = 0; k < wheels.size(); ++k) {
        COGFORM_TRY_ASSIGN(const int idx, ComponentRef(t, wheels[k]));
        if (t.components[idx].kind != ComponentKind::kWheel) return wheels[k].Fail("'" + t.components[idx].id + "' is not a wheel");
        f.parts.push_back(idx);
      }
      COGFORM_TRY_ASSIGN(f.driver, ComponentRef(t, fj["driver"]));
      COGFORM_TRY_ASSIGN(f.speed, fj["speed"].NumberOr(f.speed));
      if (f.parts.size() < 2 && f.speed <= 0) return fj.Fail("one wheel needs a target 'speed' (mm per motor radian)");
    } else {
      return fj["type"].Fail("unknown functional constraint '" + type +
                             "' (parallel, perpendicular, coaxial, midplane, equal, proportional, equal_linear_speed)");
    }
    if (!s) return s.error();
    t.functionals.push_back(f);
  }

  const JsonField drivers = root["drivers"];
  if (auto ok = drivers.ArrayIfGiven("expected an array"); !ok) return ok.error();
  for (size_t i = 0; i < drivers.size(); ++i) {
    const JsonField dj = drivers[i];
    if (auto ok = dj.Object("a driver is {\"component\": ID, \"role\": \"drive\" or \"steer\"}"); !ok) return ok.error();
    Driver d;
    COGFORM_TRY_ASSIGN(d.component, ComponentRef(t, dj["component"]));
    COGFORM_TRY_ASSIGN(d.role, dj["role"].StringOr("drive"));
    if (dj.contains("range_deg")) {
      const JsonField range = dj["range_deg"];
      const char* how = "expected [lo, hi] in degrees with -180 <= lo < hi <= 180";
      if (!range.is_array() || range.size() != 2 || !range[0].is_number() || !range[1].is_number()) return range.Fail(how);
      COGFORM_TRY_ASSIGN(d.range_lo_deg, range[0].Number());
      COGFORM_TRY_ASSIGN(d.range_hi_deg, range[1].Number());
      if (!(d.range_lo_deg < d.range_hi_deg) || d.range_lo_deg < -180 || d.range_hi_deg > 180) return range.Fail(how);
    }
    t.drivers.push_back(d);
  }
  return t;
}

Result<MechanismTemplate> LoadTemplate(const std::string& path) {
  auto text = ReadTextFile(path, "the template");
  if (!text) return text.error();
  return ParseTemplate(*text, path);
}

}  // namespace cogform
