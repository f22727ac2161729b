#include "io/edit_script.h"

#include "io/component_ref.h"
#include "io/json_util.h"
#include "io/shape_edit_json.h"

namespace cogform {

Result<std::vector<Edit>> ParseEditScript(const std::string& text, const std::string& source,
                                          const MechanismTemplate& t) {
  auto parsed = ParseJsonText(text, source);
  if (!parsed) return parsed.error();
  const JsonField root(*parsed, source);
  if (!root.is_object() || !root["edits"].is_array())
    return root.Fail("an edit script is an object with an array \"edits\"");
  std::vector<Edit> edits;
  const JsonField list = root["edits"];
  for (size_t i = 0; i < list.size(); ++i) {
    const JsonField e = list[i];
    if (auto s = e.Object("an edit must be an object"); !s) return s.error();
    Edit edit;
    edit.json_path = e.path();
    if (e.contains("drag")) {
      edit.kind = Edit::Kind::kDrag;
      COGFORM_TRY_ASSIGN(edit.component, ReadComponentRef(t, e["drag"]));
      // "to": absolute targets; "by": offsets from where the part is when the edit starts, the
      // polyline starting there.
      edit.relative = e.contains("by");
      if (edit.relative && e.contains("to")) return e.Fail("a drag has either \"to\" (targets) or \"by\" (offsets), not both");
      const JsonField to = e[edit.relative ? "by" : "to"];
      if (!to.is_array() || to.size() == 0)
        return to.Fail(edit.relative ? "expected a list of [dx, dy, dz] offsets" : "expected a list of [x, y, z] targets");
      if (edit.relative) edit.path.push_back(Eigen::Vector3d::Zero());
      // A single point is allowed too: "to": [x, y, z].
      if (to[0].is_number()) {
        COGFORM_TRY_ASSIGN(Eigen::Vector3d p, to.Vector3());
        edit.path.push_back(p);
      } else {
        for (size_t k = 0; k < to.size(); ++k) {
          COGFORM_TRY_ASSIGN(Eigen::Vector3d p, to[k].Vector3());
          edit.path.push_back(p);
        }
      }
      if (e.contains("steps")) {
        // Subdivide the polyline from the first target into this many equal steps per segment.
        constexpr long long kMaxSteps = 10000;
        auto steps_read = e["steps"].Integer(1, kMaxSteps);
        if (!steps_read) return e["steps"].Fail("expected a whole number of steps from 1 to 10000");
        const int steps = static_cast<int>(*steps_read);
        // Counted before anything is allocated.
        if ((edit.path.size() - 1) * static_cast<double>(steps) + 1 > 100000)
          return e.Fail("the drag would have " + std::to_string((edit.path.size() - 1) * steps + 1) +
                        " targets; at most 100000 (fewer steps or fewer points)");
        std::vector<Eigen::Vector3d> dense{edit.path.front()};
        for (size_t k = 1; k < edit.path.size(); ++k)
          for (int s = 1; s <= steps; ++s) dense.push_back(edit.path[k - 1] + (edit.path[k] - edit.path[k - 1]) * (double(s) / steps));
        edit.path = dense;
      }
      if (edit.relative) edit.path.erase(edit.path.begin());  // the start itself is no step
      constexpr size_t kMaxTargets = 100000;
      if (edit.path.size() > kMaxTargets)
        return e.Fail("the drag has " + std::to_string(edit.path.size()) + " targets; at most 100000 (fewer steps or fewer points)");
      COGFORM_TRY_ASSIGN(edit.release, e["release"].BoolOr(true));
    } else if (e.contains("remove_user_constraint")) {
      edit.kind = Edit::Kind::kRemoveUserConstraint;
      COGFORM_TRY_ASSIGN(edit.component, ReadComponentRef(t, e["remove_user_constraint"]));
    } else if (e.contains("set")) {
      edit.kind = Edit::Kind::kSet;
      const JsonField s = e["set"];
      if (auto ok = s.Object("expected {\"component\": ID, \"param\": NAME, \"value\": NUMBER}"); !ok) return ok.error();
      COGFORM_TRY_ASSIGN(edit.component, ReadComponentRef(t, s["component"]));
      COGFORM_TRY_ASSIGN(edit.slot, ReadScalarSlot(t.components[edit.component].kind, s["param"]));
      COGFORM_TRY_ASSIGN(edit.value, s["value"].Number());
      COGFORM_TRY_ASSIGN(edit.keep_fixed, s["fix"].BoolOr(false));
    } else if (e.contains("priority")) {
      edit.kind = Edit::Kind::kPriority;
      const JsonField s = e["priority"];
      if (auto ok = s.Object("expected {\"component\": ID, \"weight\": NUMBER}"); !ok) return ok.error();
      COGFORM_TRY_ASSIGN(edit.component, ReadComponentRef(t, s["component"]));
      COGFORM_TRY_ASSIGN(edit.value, s["weight"].Number());
      if (edit.value <= 0) return s["weight"].Fail("must be positive");
    } else if (e.contains("solve")) {
      edit.kind = Edit::Kind::kSolve;
    } else if (e.contains("round_teeth")) {
      edit.kind = Edit::Kind::kRoundTeeth;
    } else if (e.contains("shape")) {
      edit.kind = Edit::Kind::kShape;
      COGFORM_TRY_ASSIGN(edit.shape, ParseShapeEdit(e["shape"]));
    } else {
      return e.Fail("unknown edit (drag, remove_user_constraint, set, priority, solve, round_teeth, shape)");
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
