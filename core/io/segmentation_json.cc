#include "io/segmentation_json.h"

#include <filesystem>
#include <set>
#include <sstream>

#include "io/json_util.h"

namespace cogform {

using nlohmann::json;

namespace {

// One part name per line; blank lines and lines starting with # are skipped.
Status ReadFaceLabels(const std::string& path, const ShapeSegmentation& seg, size_t faces, std::vector<int>* out) {
  auto text = ReadTextFile(path, "the face label file");
  if (!text) return text.error();
  std::istringstream in(*text);
  std::string line;
  int line_no = 0;
  out->clear();
  while (std::getline(in, line)) {
    ++line_no;
    size_t a = line.find_first_not_of(" \t\r"), b = line.find_last_not_of(" \t\r");
    if (a == std::string::npos || line[a] == '#') continue;
    std::string name = line.substr(a, b - a + 1);
    int part = -2;
    if (name == "body") part = -1;
    for (size_t k = 0; k < seg.parts.size(); ++k)
      if (seg.parts[k].name == name) part = static_cast<int>(k);
    if (part == -2)
      return MakeError(path + ":" + std::to_string(line_no) + ": '" + name + "' is not a part of the segmentation (nor \"body\")");
    out->push_back(part);
  }
  if (out->size() != faces)
    return MakeError(path + ": " + std::to_string(out->size()) + " labels for a shape of " + std::to_string(faces) +
                     " triangles: give one per triangle, in the file's order");
  return Ok{};
}

}  // namespace

Result<ShapeSegmentation> LoadSegmentation(const std::string& path, const MechanismTemplate& t, const TargetShape& shape) {
  auto text = ReadTextFile(path);
  if (!text) return text.error();
  return ParseSegmentation(*text, path, t, shape);
}

Result<ShapeSegmentation> ParseSegmentation(const std::string& text, const std::string& path, const MechanismTemplate& t,
                                            const TargetShape& shape) {
  auto j = ParseJsonText(text, path);
  if (!j) return j.error();
  JsonReader r(path);
  ShapeSegmentation seg;
  seg.source = path;
  if (!j->is_object() || !j->contains("parts") || !(*j)["parts"].is_array())
    return r.Fail("parts", "a segmentation is an object with an array \"parts\"");
  const json& parts = (*j)["parts"];
  bool labelled = j->contains("face_labels");
  std::set<std::string> names;
  std::set<int> taken;
  for (size_t k = 0; k < parts.size(); ++k) {
    std::string at = "parts[" + std::to_string(k) + "]";
    const json& p = parts[k];
    if (!p.is_object()) return r.Fail(at, "a part is an object with name, handles and planes");
    ShapePart part;
    auto name = r.String(p.value("name", json()), at + ".name");
    if (!name) return name.error();
    if (name->empty() || *name == "body") return r.Fail(at + ".name", "a moving part needs a name other than \"body\" (the rest of the shape)");
    if (!names.insert(*name).second) return r.Fail(at + ".name", "'" + *name + "' names two parts");
    part.name = *name;
    for (const std::string field : {"handles", "components"}) {
      bool handles = field == "handles";
      const json& list = p.value(field, json::array());
      std::string lat = at + "." + field;
      if (!list.is_array()) return r.Fail(lat, "expected an array of component ids");
      for (size_t i = 0; i < list.size(); ++i) {
        auto id = r.String(list[i], lat + "[" + std::to_string(i) + "]");
        if (!id) return id.error();
        int c = t.IndexOf(*id);
        if (c < 0) return r.Fail(lat + "[" + std::to_string(i) + "]", "no component '" + *id + "' in " + t.source);
        bool handle = t.components[c].kind == ComponentKind::kHandle;
        if (handles && !handle) return r.Fail(lat + "[" + std::to_string(i) + "]", "'" + *id + "' is not a handle");
        if (!taken.insert(c).second) return r.Fail(lat + "[" + std::to_string(i) + "]", "'" + *id + "' already belongs to another part");
        (handles ? part.handles : part.components).push_back(c);
      }
    }
    if (part.handles.empty()) return r.Fail(at + ".handles", "a moving part must be held by at least one handle");
    const json& planes = p.value("planes", json::array());
    if (!planes.is_array()) return r.Fail(at + ".planes", "expected an array of {point, normal}");
    if (planes.empty() && !labelled) return r.Fail(at + ".planes", "give the part's cutting planes, or a \"face_labels\" file for all parts");
    for (size_t i = 0; i < planes.size(); ++i) {
      std::string pat = at + ".planes[" + std::to_string(i) + "]";
      if (!planes[i].is_object()) return r.Fail(pat, "a cutting plane is {\"point\": [x, y, z], \"normal\": [x, y, z]}");
      auto point = r.Vector3(planes[i].value("point", json()), pat + ".point");
      if (!point) return point.error();
      auto normal = r.Vector3(planes[i].value("normal", json()), pat + ".normal");
      if (!normal) return normal.error();
      if (normal->norm() < 1e-9) return r.Fail(pat + ".normal", "must not be zero");
      part.planes.push_back({*point, normal->normalized()});
    }
    seg.parts.push_back(std::move(part));
  }
  if (labelled) {
    auto file = r.String((*j)["face_labels"], "face_labels");
    if (!file) return file.error();
    std::filesystem::path lp(*file);
    if (lp.is_relative()) lp = std::filesystem::path(path).parent_path() / lp;
    auto s = ReadFaceLabels(lp.string(), seg, shape.mesh.triangles.size(), &seg.face_part);
    if (!s) return s.error();
  } else {
    seg.face_part = LabelFacesByPlanes(shape.mesh, seg.parts);
  }
  for (int f : seg.face_part)
    if (f >= 0) seg.parts[f].faces++;
  for (size_t k = 0; k < seg.parts.size(); ++k)
    if (seg.parts[k].faces == 0)
      return r.Fail("parts[" + std::to_string(k) + "]", "'" + seg.parts[k].name + "' has no faces of the shape: its planes cut nothing off (or no label names it)");
  FitBorderPlanes(shape.mesh, &seg);
  return seg;
}

}  // namespace cogform
