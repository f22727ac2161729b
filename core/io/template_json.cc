#include "io/template_json.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>

#include "geometry/surface_samples.h"
#include "io/json_util.h"
#include "model/connection_rules.h"

namespace cogform {
namespace {

using nlohmann::json;

#define COGFORM_CONCAT_INNER(a, b) a##b
#define COGFORM_CONCAT(a, b) COGFORM_CONCAT_INNER(a, b)
#define COGFORM_TRY_ASSIGN(lhs, expr) COGFORM_TRY_ASSIGN_IMPL(lhs, expr, COGFORM_CONCAT(result_, __LINE__))
#define COGFORM_TRY_ASSIGN_IMPL(lhs, expr, tmp) \
  auto tmp = (expr);                            \
  if (!tmp) return tmp.error();                 \
  lhs = *tmp

Result<int> ComponentRef(const MechanismTemplate& t, const JsonReader& r, const json& j,
                         const std::string& path) {
  auto id = r.String(j, path);
  if (!id) return id.error();
  int i = t.IndexOf(*id);
  if (i < 0) return r.Fail(path, "no component has id '" + *id + "'");
  return i;
}

// A bound's end given as a share of the shape, "45% height" (height, length or width), or as
// {"max": [32, "45% height"]} / {"min": [...]}: the larger or smaller of a number (mm, left in mm)
// and a share. A plain number gives an unset share and leaves mm alone.
Result<ShapeShare> ParseShapeShare(const JsonReader& r, const json& j, const std::string& path, double* mm) {
  ShapeShare share;
  auto parse_text = [&](const std::string& text, const std::string& at) -> Status {
    const char* p = text.c_str();
    char* end = nullptr;
    double percent = std::strtod(p, &end);
    std::string rest = end == p ? text : std::string(end);
    auto trim = [](std::string t) {
      size_t a = t.find_first_not_of(' '), b = t.find_last_not_of(' ');
      return a == std::string::npos ? std::string() : t.substr(a, b - a + 1);
    };
    rest = trim(rest);
    const std::string what = "expected a number (mm) or a share of the shape such as \"45% height\" (height, length or width), not '" + text + "'";
    if (end == p || !std::isfinite(percent) || percent <= 0 || percent > 1000 || rest.empty() || rest[0] != '%')
      return r.Fail(at, what);
    rest = trim(rest.substr(1));
    if (rest == "height") share.extent = 'z';
    else if (rest == "length") share.extent = 'x';
    else if (rest == "width") share.extent = 'y';
    else return r.Fail(at, what);
    share.fraction = percent / 100;
    return Ok{};
  };
  if (j.is_number()) {
    COGFORM_TRY_ASSIGN(*mm, r.Number(j, path));
    return share;
  }
  if (j.is_string()) {
    auto s = parse_text(j.get<std::string>(), path);
    if (!s) return s.error();
    return share;
  }
  const char* how = "expected a number (mm), a share of the shape (\"45% height\") or {\"max\": [MM, SHARE]} / {\"min\": [MM, SHARE]}";
  if (!j.is_object() || j.size() != 1 || !(j.contains("max") || j.contains("min"))) return r.Fail(path, how);
  const bool larger = j.contains("max");
  const json& pair = larger ? j["max"] : j["min"];
  const std::string pp = path + (larger ? ".max" : ".min");
  if (!pair.is_array() || pair.size() != 2) return r.Fail(pp, "expected [MM, SHARE]: a number and a share such as \"45% height\"");
  int number = pair[0].is_number() ? 0 : pair[1].is_number() ? 1 : -1;
  if (number < 0 || !pair[1 - number].is_string())
    return r.Fail(pp, "expected [MM, SHARE]: a number and a share such as \"45% height\"");
  COGFORM_TRY_ASSIGN(*mm, r.Number(pair[number], pp + "[" + std::to_string(number) + "]"));
  auto s = parse_text(pair[1 - number].get<std::string>(), pp + "[" + std::to_string(1 - number) + "]");
  if (!s) return s.error();
  share.combine = larger ? '>' : '<';
  return share;
}

Result<ComponentSpec> ParseComponent(const JsonReader& r, const json& j, const std::string& path) {
  if (!j.is_object()) return r.Fail(path, "a component must be an object");
  ComponentSpec c;
  c.json_path = path;
  COGFORM_TRY_ASSIGN(c.id, r.String(j.value("id", json()), path + ".id"));
  if (c.id.empty()) return r.Fail(path + ".id", "the id is empty");
  std::string type;
  COGFORM_TRY_ASSIGN(type, r.String(j.value("type", json()), path + ".type"));
  auto kind = KindFromName(type);
  if (!kind) {
    std::string known;
    for (const auto& k : AllKinds()) known += std::string(known.empty() ? "" : ", ") + k.name;
    return r.Fail(path + ".type", "unknown component type '" + type + "' (known: " + known + ")");
  }
  c.kind = *kind;
  COGFORM_TRY_ASSIGN(c.position, r.Vector3(j.value("position", json()), path + ".position"));
  COGFORM_TRY_ASSIGN(c.axis, r.Vector3(j.value("axis", json()), path + ".axis"));
  if (c.axis.norm() < 1e-9) return r.Fail(path + ".axis", "the axis is the zero vector");
  c.axis.normalize();
  const auto& info = KindInfo(c.kind);
  for (size_t s = 0; s < info.scalars.size(); ++s) {
    std::string name = info.scalars[s];
    COGFORM_TRY_ASSIGN(c.scalars[s], r.Number(j.value(name, json()), path + "." + name));
  }
  if (j.contains("bounds")) {
    const json& b = j["bounds"];
    if (!b.is_object()) return r.Fail(path + ".bounds", "expected an object of [lo, hi] pairs");
    for (auto it = b.begin(); it != b.end(); ++it) {
      std::string bp = path + ".bounds." + it.key();
      int s = ScalarSlot(c.kind, it.key());
      if (s < 0) return r.Fail(bp, "a " + type + " has no parameter '" + it.key() + "'");
      if (!it->is_array() || it->size() != 2) return r.Fail(bp, "expected [lo, hi]");
      ScalarBound bound;
      COGFORM_TRY_ASSIGN(bound.lo_share, ParseShapeShare(r, (*it)[0], bp + "[0]", &bound.lo));
      COGFORM_TRY_ASSIGN(bound.hi_share, ParseShapeShare(r, (*it)[1], bp + "[1]", &bound.hi));
      if (bound.lo_share.is_set() && !bound.lo_share.combine) bound.lo = -1e300;
      if (bound.hi_share.is_set() && !bound.hi_share.combine) bound.hi = 1e300;
      if (bound.lo > bound.hi) return r.Fail(bp, "lower bound above upper bound");
      // A share of the shape is checked when the shape is known (ResolveShapeBounds).
      if (!bound.is_relative() && (c.scalars[s] < bound.lo || c.scalars[s] > bound.hi))
        return r.Fail(bp, "the value " + std::to_string(c.scalars[s]) + " lies outside its bounds");
      if (bound.lo_share.is_set() && bound.hi_share.is_set() && bound.lo_share.extent == bound.hi_share.extent &&
          bound.lo_share.fraction > bound.hi_share.fraction)
        return r.Fail(bp, "lower bound above upper bound");
      c.bounds[s] = bound;
    }
  }
  for (auto it = j.begin(); it != j.end(); ++it) {
    static const std::set<std::string> common = {"id", "type", "position", "axis", "bounds", "inside", "outside", "note"};
    bool known = common.count(it.key()) > 0;
    for (const char* s : info.scalars) known |= it.key() == s;
    if (!known) return r.Fail(path + "." + it.key(), "a " + type + " has no parameter '" + it.key() + "'");
  }
  if (j.contains("inside")) {
    if (!j["inside"].is_boolean()) return r.Fail(path + ".inside", "expected true or false");
    c.is_inside = j["inside"].get<bool>();
  }
  if (j.contains("outside")) {
    if (!j["outside"].is_boolean()) return r.Fail(path + ".outside", "expected true or false");
    c.is_outside = j["outside"].get<bool>();
    if (c.is_outside && c.is_inside) return r.Fail(path + ".outside", "a part cannot be both inside and outside the shape");
    if (c.is_outside && !HasOutsideSamples(c.kind))
      return r.Fail(path + ".outside", "only wide parts (wheels, propellers, gears, disks, boards) can be kept outside, not a " + type);
  }
  return c;
}

}  // namespace

Result<FabricationParameters> ParseFabrication(const JsonReader& r, const json& f, const std::string& path, FabricationParameters out) {
  if (!f.is_object()) return r.Fail(path, "expected an object");
  for (auto [key, value] : {std::pair{"shell_thickness", &out.shell_thickness}, std::pair{"min_gap", &out.min_gap},
                            std::pair{"min_teeth", &out.min_teeth}, std::pair{"gear_module", &out.gear_module}}) {
    if (!f.contains(key)) continue;
    auto v = r.Number(f[key], path + "." + key);
    if (!v) return v.error();
    *value = *v;
  }
  if (auto problem = CheckFabrication(out)) return r.Fail(path + "." + problem->key, problem->name + " " + problem->why);
  return out;
}

Result<MechanismTemplate> ParseTemplate(const std::string& text, const std::string& source) {
  auto parsed = ParseJsonText(text, source);
  if (!parsed) return parsed.error();
  const json& root = *parsed;
  JsonReader r(source);
  MechanismTemplate t;
  t.source = source;
  if (!root.is_object()) return r.Fail("$", "a template must be a JSON object");
  t.name = root.value("name", std::string("unnamed"));

  if (root.contains("fabrication")) {
    auto f = ParseFabrication(r, root["fabrication"], "fabrication", t.fabrication);
    if (!f) return f.error();
    t.fabrication = *f;
  }

  const json& comps = root.value("components", json());
  if (!comps.is_array() || comps.empty()) return r.Fail("components", "expected a non-empty array of components");
  // Every unconnected pair gets a collision term: 500 parts are 125000 pairs, 10000 would be 50M.
  constexpr size_t kMaxComponents = 500;
  if (comps.size() > kMaxComponents)
    return r.Fail("components", "has " + std::to_string(comps.size()) + " components; a template may have at most 500");
  for (size_t i = 0; i < comps.size(); ++i) {
    std::string path = "components[" + std::to_string(i) + "]";
    auto c = ParseComponent(r, comps[i], path);
    if (!c) return c.error();
    if (t.IndexOf(c->id) >= 0) return r.Fail(path + ".id", "duplicate id '" + c->id + "'");
    t.components.push_back(*c);
  }
  int grounds = 0;
  for (const auto& c : t.components) grounds += c.kind == ComponentKind::kGroundPlane;
  if (grounds > 1) return r.Fail("components", "more than one ground_plane");

  const json& conns = root.value("connections", json::array());
  if (!conns.is_array()) return r.Fail("connections", "expected an array");
  for (size_t i = 0; i < conns.size(); ++i) {
    std::string path = "connections[" + std::to_string(i) + "]";
    const json& cj = conns[i];
    if (!cj.is_object()) return r.Fail(path, "a connection must be an object");
    Connection c;
    c.json_path = path;
    std::string type;
    COGFORM_TRY_ASSIGN(type, r.String(cj.value("type", json()), path + ".type"));
    if (type == "FIX") c.type = ConnectionType::kFix;
    else if (type == "SLIDE") c.type = ConnectionType::kSlide;
    else if (type == "TOUCH") c.type = ConnectionType::kTouch;
    else if (type == "PARALLEL") c.type = ConnectionType::kParallel;
    else if (type == "COLLISION") return r.Fail(path + ".type", "COLLISION is the default between unconnected parts: leave the pair unconnected");
    else return r.Fail(path + ".type", "unknown connection type '" + type + "' (FIX, SLIDE, TOUCH or PARALLEL)");
    COGFORM_TRY_ASSIGN(c.a, ComponentRef(t, r, cj.value("a", json()), path + ".a"));
    COGFORM_TRY_ASSIGN(c.b, ComponentRef(t, r, cj.value("b", json()), path + ".b"));
    if (c.a == c.b) return r.Fail(path, "a component cannot connect to itself");
    if (cj.contains("at")) {
      COGFORM_TRY_ASSIGN(c.at, r.String(cj["at"], path + ".at"));
    }
    std::string problem = ConnectionProblem(c.type, t.components[c.a].kind, t.components[c.b].kind, c.at);
    if (!problem.empty()) return r.Fail(path, problem);
    t.connections.push_back(c);
  }

  const json& funcs = root.value("functional", json::array());
  if (!funcs.is_array()) return r.Fail("functional", "expected an array");
  for (size_t i = 0; i < funcs.size(); ++i) {
    std::string path = "functional[" + std::to_string(i) + "]";
    const json& fj = funcs[i];
    if (!fj.is_object()) return r.Fail(path, "a functional constraint must be an object");
    FunctionalSpec f;
    f.json_path = path;
    std::string type;
    COGFORM_TRY_ASSIGN(type, r.String(fj.value("type", json()), path + ".type"));
    auto refs = [&](std::initializer_list<const char*> keys) -> Status {
      for (const char* k : keys) {
        int idx;
        COGFORM_TRY_ASSIGN(idx, ComponentRef(t, r, fj.value(k, json()), path + "." + k));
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
          if (t.components[p].kind != ComponentKind::kAxle) s = r.Fail(path, "coaxial relates two axles");
    } else if (type == "midplane") {
      f.type = FunctionalType::kMidplane;
      s = refs({"part", "a", "b"});
    } else if (type == "equal") {
      f.type = FunctionalType::kEqualScalar;
      s = refs({"a", "b"});
      if (!s) return s.error();
      std::string scalar;
      COGFORM_TRY_ASSIGN(scalar, r.String(fj.value("scalar", json()), path + ".scalar"));
      for (int k = 0; k < 2; ++k) {
        const ComponentSpec& c = t.components[f.parts[k]];
        int slot = ScalarSlot(c.kind, scalar);
        if (slot < 0) return r.Fail(path + ".scalar", "'" + c.id + "' (" + KindInfo(c.kind).name + ") has no scalar '" + scalar + "'");
        if (k == 1 && slot != f.slot)
          return r.Fail(path + ".scalar", "'" + scalar + "' means different things for '" + t.components[f.parts[0]].id + "' and '" + c.id + "'");
        f.slot = slot;
      }
    } else if (type == "proportional") {
      // Every listed scalar of every listed part keeps its ratio to the others at the template's
      // values: the group scales as one.
      f.type = FunctionalType::kProportional;
      const json& parts = fj.value("parts", json());
      const json& scalars = fj.value("scalars", json());
      if (!parts.is_array() || parts.size() < 2) return r.Fail(path + ".parts", "expected an array of at least two component ids");
      if (!scalars.is_array() || scalars.empty())
        return r.Fail(path + ".scalars", "expected a non-empty array of scalar names (\"length\", \"crank_radius\", ...)");
      std::vector<std::string> names;
      for (size_t k = 0; k < scalars.size(); ++k) {
        std::string name;
        COGFORM_TRY_ASSIGN(name, r.String(scalars[k], path + ".scalars[" + std::to_string(k) + "]"));
        names.push_back(name);
      }
      for (size_t k = 0; k < parts.size(); ++k) {
        const std::string part_path = path + ".parts[" + std::to_string(k) + "]";
        int idx;
        COGFORM_TRY_ASSIGN(idx, ComponentRef(t, r, parts[k], part_path));
        if (std::find(f.parts.begin(), f.parts.end(), idx) != f.parts.end())
          return r.Fail(part_path, "'" + t.components[idx].id + "' is listed twice");
        const ComponentSpec& c = t.components[idx];
        bool any = false;
        for (const std::string& name : names) {
          int slot = ScalarSlot(c.kind, name);
          if (slot < 0) continue;
          any = true;
          const double v = c.scalars[slot];
          if (!(std::abs(v) > 1e-9))
            return r.Fail(part_path, "'" + c.id + "''s " + name + " is 0: a ratio to it means nothing");
          if (c.bounds[slot].is_fixed())
            return r.Fail(part_path, "'" + c.id + "''s " + name + " is fixed by its bounds, so the group could not scale at all: give it a range (" +
                                         c.json_path + ".bounds." + name + ")");
          f.parts.push_back(idx);
          f.slots.push_back(slot);
          f.values.push_back(v);
        }
        if (!any) return r.Fail(part_path, "'" + c.id + "' (" + KindInfo(c.kind).name + ") has none of the listed scalars");
      }
      // Distances between parts that scale with the group: a linkage's ground links.
      const json& pairs = fj.value("axis_distances", json::array());
      if (!pairs.is_array()) return r.Fail(path + ".axis_distances", "expected an array of [axis part, other part] pairs");
      for (size_t k = 0; k < pairs.size(); ++k) {
        const std::string pair_path = path + ".axis_distances[" + std::to_string(k) + "]";
        if (!pairs[k].is_array() || pairs[k].size() != 2) return r.Fail(pair_path, "expected [axis part, other part]");
        int a, b;
        COGFORM_TRY_ASSIGN(a, ComponentRef(t, r, pairs[k][0], pair_path + "[0]"));
        COGFORM_TRY_ASSIGN(b, ComponentRef(t, r, pairs[k][1], pair_path + "[1]"));
        const Eigen::Vector3d q = t.components[b].position - t.components[a].position;
        const Eigen::Vector3d d = t.components[a].axis.normalized();
        const double distance = (q - q.dot(d) * d).norm();
        if (!(distance > 1e-6))
          return r.Fail(pair_path, "'" + t.components[b].id + "' lies on '" + t.components[a].id + "''s axis: a ratio to that distance means nothing");
        f.axis_pairs.push_back({a, b});
        f.axis_values.push_back(distance);
      }
    } else if (type == "equal_linear_speed") {
      f.type = FunctionalType::kEqualLinearSpeed;
      const json& wheels = fj.value("wheels", json());
      if (!wheels.is_array() || wheels.empty()) return r.Fail(path + ".wheels", "expected a non-empty array of wheel ids");
      for (size_t k = 0; k < wheels.size(); ++k) {
        int idx;
        COGFORM_TRY_ASSIGN(idx, ComponentRef(t, r, wheels[k], path + ".wheels[" + std::to_string(k) + "]"));
        if (t.components[idx].kind != ComponentKind::kWheel)
          return r.Fail(path + ".wheels[" + std::to_string(k) + "]", "'" + t.components[idx].id + "' is not a wheel");
        f.parts.push_back(idx);
      }
      COGFORM_TRY_ASSIGN(f.driver, ComponentRef(t, r, fj.value("driver", json()), path + ".driver"));
      if (fj.contains("speed")) {
        COGFORM_TRY_ASSIGN(f.speed, r.Number(fj["speed"], path + ".speed"));
      }
      if (f.parts.size() < 2 && f.speed <= 0)
        return r.Fail(path, "one wheel needs a target 'speed' (mm per motor radian)");
    } else {
      return r.Fail(path + ".type", "unknown functional constraint '" + type +
                                        "' (parallel, perpendicular, coaxial, midplane, equal, proportional, equal_linear_speed)");
    }
    if (!s) return s.error();
    t.functionals.push_back(f);
  }

  const json& drivers = root.value("drivers", json::array());
  if (!drivers.is_array()) return r.Fail("drivers", "expected an array");
  for (size_t i = 0; i < drivers.size(); ++i) {
    std::string path = "drivers[" + std::to_string(i) + "]";
    Driver d;
    COGFORM_TRY_ASSIGN(d.component, ComponentRef(t, r, drivers[i].value("component", json()), path + ".component"));
    d.role = drivers[i].value("role", std::string("drive"));
    if (drivers[i].contains("range_deg")) {
      const json& range = drivers[i]["range_deg"];
      if (!range.is_array() || range.size() != 2 || !range[0].is_number() || !range[1].is_number() ||
          !(range[0].get<double>() < range[1].get<double>()) || range[0].get<double>() < -180 || range[1].get<double>() > 180)
        return r.Fail(path + ".range_deg", "expected [lo, hi] in degrees with -180 <= lo < hi <= 180");
      d.range_lo_deg = range[0].get<double>();
      d.range_hi_deg = range[1].get<double>();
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
