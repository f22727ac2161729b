#include "io/shape_edit_json.h"

namespace cogform {

using nlohmann::json;

json ShapeEditToJson(const ShapeEdit& edit) {
  json slabs = json::array();
  const char* axes[3] = {"x", "y", "z"};
  for (const auto& s : edit.slabs) slabs.push_back({{"axis", axes[s.axis]}, {"cut", s.cut_mm}, {"amount", s.amount_mm}});
  return {{"scale", {edit.scale.x(), edit.scale.y(), edit.scale.z()}}, {"slabs", slabs}};
}

Result<ShapeEdit> ParseShapeEdit(const JsonReader& r, const json& j, const std::string& path) {
  ShapeEdit edit;
  if (!j.is_object()) return r.Fail(path, "a shape edit is an object with \"scale\" and \"slabs\"");
  if (j.contains("scale")) {
    auto scale = r.Vector3(j["scale"], path + ".scale");
    if (!scale) return scale.error();
    edit.scale = *scale;
  }
  const json& slabs = j.value("slabs", json::array());
  if (!slabs.is_array()) return r.Fail(path + ".slabs", "expected an array");
  for (size_t i = 0; i < slabs.size(); ++i) {
    std::string at = path + ".slabs[" + std::to_string(i) + "]";
    if (!slabs[i].is_object()) return r.Fail(at, "a slab stretch is an object with axis, cut and amount");
    SlabStretch s;
    auto axis = r.String(slabs[i].value("axis", json()), at + ".axis");
    if (!axis) return axis.error();
    if (*axis != "x" && *axis != "y" && *axis != "z") return r.Fail(at + ".axis", "must be \"x\", \"y\" or \"z\"");
    s.axis = (*axis)[0] - 'x';
    auto cut = r.Number(slabs[i].value("cut", json()), at + ".cut");
    if (!cut) return cut.error();
    auto amount = r.Number(slabs[i].value("amount", json()), at + ".amount");
    if (!amount) return amount.error();
    s.cut_mm = *cut;
    s.amount_mm = *amount;
    edit.slabs.push_back(s);
  }
  return edit;
}

}  // namespace cogform
