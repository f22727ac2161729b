#include "io/shape_edit_json.h"

namespace cogform {

using nlohmann::json;

json ShapeEditToJson(const ShapeEdit& edit) {
  json slabs = json::array();
  const char* axes[3] = {"x", "y", "z"};
  for (const auto& s : edit.slabs) slabs.push_back({{"axis", axes[s.axis]}, {"cut", s.cut_mm}, {"amount", s.amount_mm}});
  return {{"scale", {edit.scale.x(), edit.scale.y(), edit.scale.z()}}, {"slabs", slabs}};
}

Result<ShapeEdit> ParseShapeEdit(const JsonField& j) {
  ShapeEdit edit;
  if (auto ok = j.Object("a shape edit is an object with \"scale\" and \"slabs\""); !ok) return ok.error();
  if (j.contains("scale")) {
    COGFORM_TRY_ASSIGN(edit.scale, j["scale"].Vector3());
  }
  const JsonField slabs = j["slabs"];
  if (auto ok = slabs.ArrayIfGiven("expected an array of {axis, cut, amount}"); !ok) return ok.error();
  for (size_t i = 0; i < slabs.size(); ++i) {
    const JsonField slab = slabs[i];
    if (auto ok = slab.Object("a slab stretch is an object with axis, cut and amount"); !ok) return ok.error();
    SlabStretch s;
    COGFORM_TRY_ASSIGN(const std::string axis, slab["axis"].String());
    if (axis != "x" && axis != "y" && axis != "z") return slab["axis"].Fail("must be \"x\", \"y\" or \"z\"");
    s.axis = axis[0] - 'x';
    COGFORM_TRY_ASSIGN(s.cut_mm, slab["cut"].Number());
    COGFORM_TRY_ASSIGN(s.amount_mm, slab["amount"].Number());
    edit.slabs.push_back(s);
  }
  return edit;
}

}  // namespace cogform
