#include "io/edit_script.h"


#include "io/component_ref.h"

namespace cogform {

using nlohmann::json;

Result<std::vector<Edit>> ParseEditScript(const std::string& text, const std::string& source,
                                          const MechanismTemplate& t) {
  auto parsed = ParseJsonText(text, source);
  if (!parsed) return parsed.error();
  JsonReader r(source);
  const json& root = *parsed;
  if (!root.is_object() || !root.contains("edits") || !root["edits"].is_array())
    return r.Fail("$", "an edit script is an object with an array \"edits\"");
  std::vector<Edit> edits;
  const json& list = root["edits"];
  auto component = [&](const json& j, const std::string& path) { return ReadComponentRef(r, t, j, path); };
  for (size_t i = 0; i < list.size(); ++i) {
    std::string path = "edits[" + std::to_string(i) + "]";
    const json& e = list[i];
    if (!e.is_object()) return r.Fail(path, "an edit must be an object");
    Edit edit;
    edit.json_path = path;
    if (e.contains("drag")) {
      edit.kind = Edit::Kind::kDrag;
      auto c = component(e["drag"], path + ".drag");
      if (!c) return c.error();
      edit.component = *c;
      const json& to = e.value("to", json());
      if (!to.is_array() || to.empty()) return r.Fail(path + ".to", "expected a list of [x, y, z] targets");
      // A single point is allowed too: "to": [x, y, z].
      if (to[0].is_number()) {
        auto p = r.Vector3(to, path + ".to");
        if (!p) return p.error();
        edit.path.push_back(*p);
      } else {
        for (size_t k = 0; k < to.size(); ++k) {
          auto p = r.Vector3(to[k], path + ".to[" + std::to_string(k) + "]");
          if (!p) return p.error();
          edit.path.push_back(*p);
        }
      }
      if (e.contains("steps")) {
        // Subdivide the polyline from the first target into this many equal steps per segment.
        // Read as a number first: a count past 2^31 must not wrap into a small one.
        constexpr double kMaxSteps = 10000;
        if (!e["steps"].is_number_integer() || e["steps"].get<double>() < 1 || e["steps"].get<double>() > kMaxSteps)
          return r.Fail(path + ".steps", "expected a whole number of steps from 1 to 10000");
        int steps = static_cast<int>(e["steps"].get<double>());
        // Counted before anything is allocated.
        if ((edit.path.size() - 1) * static_cast<double>(steps) + 1 > 100000)
          return r.Fail(path, "the drag would have " + std::to_string((edit.path.size() - 1) * steps + 1) +
                                  " targets; at most 100000 (fewer steps or fewer points)");
        std::vector<Eigen::Vector3d> dense{edit.path.front()};
        for (size_t k = 1; k < edit.path.size(); ++k)
          for (int s = 1; s <= steps; ++s) dense.push_back(edit.path[k - 1] + (edit.path[k] - edit.path[k - 1]) * (double(s) / steps));
        edit.path = dense;
      }
      constexpr size_t kMaxTargets = 100000;
      if (edit.path.size() > kMaxTargets) {
        return r.Fail(path, "the drag has " + std::to_string(edit.path.size()) +
                                " targets; at most 100000 (fewer steps or fewer points)");
      }
      if (e.contains("release")) {
        if (!e["release"].is_boolean()) return r.Fail(path + ".release", "expected true or false");
        edit.release = e["release"].get<bool>();
      }
    } else if (e.contains("remove_user_constraint")) {
      edit.kind = Edit::Kind::kRemoveUserConstraint;
      auto c = component(e["remove_user_constraint"], path + ".remove_user_constraint");
      if (!c) return c.error();
      edit.component = *c;
    } else if (e.contains("set")) {
      edit.kind = Edit::Kind::kSet;
      const json& s = e["set"];
      auto c = component(s.value("component", json()), path + ".set.component");
      if (!c) return c.error();
      edit.component = *c;
      auto slot = ReadScalarSlot(r, t.components[*c].kind, s.value("param", json()), path + ".set.param");
      if (!slot) return slot.error();
      edit.slot = *slot;
      auto v = r.Number(s.value("value", json()), path + ".set.value");
      if (!v) return v.error();
      edit.value = *v;
      if (s.contains("fix")) {
        if (!s["fix"].is_boolean()) return r.Fail(path + ".set.fix", "expected true or false");
        edit.keep_fixed = s["fix"].get<bool>();
      }
    } else if (e.contains("priority")) {
      edit.kind = Edit::Kind::kPriority;
      const json& s = e["priority"];
      auto c = component(s.value("component", json()), path + ".priority.component");
      if (!c) return c.error();
      edit.component = *c;
      auto v = r.Number(s.value("weight", json()), path + ".priority.weight");
      if (!v) return v.error();
      if (*v <= 0) return r.Fail(path + ".priority.weight", "must be positive");
      edit.value = *v;
    } else if (e.contains("solve")) {
      edit.kind = Edit::Kind::kSolve;
    } else if (e.contains("round_teeth")) {
      edit.kind = Edit::Kind::kRoundTeeth;
    } else {
      return r.Fail(path, "unknown edit (drag, remove_user_constraint, set, priority, solve, round_teeth)");
    }
    edits.push_back(edit);
  }
  return edits;
}

Result<std::vector<Edit>> LoadEditScript(const std::string& path, const MechanismTemplate& t) {
  auto text = ReadTextFile(path, "the edit script");
  if (!text) return text.error();
  return ParseEditScript(*text, path, t);
}

}  // namespace cogform
