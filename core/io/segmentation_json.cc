#include "io/segmentation_json.h"

#include <filesystem>
#include <set>
#include <sstream>

#include "io/json_field.h"
#include "io/json_util.h"

namespace cogform {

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
  auto parsed = ParseJsonText(text, path);
  if (!parsed) return parsed.error();
  const JsonField root(*parsed, path);
  ShapeSegmentation seg;
  seg.source = path;
  if (!root.is_object() || !root["parts"].is_array())
    return root["parts"].Fail("a segmentation is an object with an array \"parts\"");
  const JsonField parts = root["parts"];
  bool labelled = root.contains("face_labels");
  std::set<std::string> names;
  std::set<int> taken;
  for (size_t k = 0; k < parts.size(); ++k) {
    const JsonField p = parts[k];
    if (auto ok = p.Object("a part is an object with name, handles and planes"); !ok) return ok.error();
    ShapePart part;
    COGFORM_TRY_ASSIGN(part.name, p["name"].String());
    if (part.name.empty() || part.name == "body")
      return p["name"].Fail("a moving part needs a name other than \"body\" (the rest of the shape)");
    if (!names.insert(part.name).second) return p["name"].Fail("'" + part.name + "' names two parts");
    for (const std::string field : {"handles", "components"}) {
      bool handles = field == "handles";
      const JsonField list = p[field];
      if (auto ok = list.ArrayIfGiven("expected an array of component ids"); !ok) return ok.error();
      for (size_t i = 0; i < list.size(); ++i) {
        COGFORM_TRY_ASSIGN(const std::string id, list[i].String());
        int c = t.IndexOf(id);
        if (c < 0) return list[i].Fail("no component '" + id + "' in " + t.source);
        bool handle = t.components[c].kind == ComponentKind::kHandle;
        if (handles && !handle) return list[i].Fail("'" + id + "' is not a handle");
        if (!taken.insert(c).second) return list[i].Fail("'" + id + "' already belongs to another part");
        (handles ? part.handles : part.components).push_back(c);
      }
    }
    if (part.handles.empty()) return p["handles"].Fail("a moving part must be held by at least one handle");
    const JsonField planes = p["planes"];
    if (auto ok = planes.ArrayIfGiven("expected an array of {point, normal}"); !ok) return ok.error();
    if (planes.size() == 0 && !labelled)
      return planes.Fail("give the part's cutting planes, or a \"face_labels\" file for all parts");
    for (size_t i = 0; i < planes.size(); ++i) {
      const JsonField plane = planes[i];
      if (auto ok = plane.Object("a cutting plane is {\"point\": [x, y, z], \"normal\": [x, y, z]}"); !ok) return ok.error();
      COGFORM_TRY_ASSIGN(const Eigen::Vector3d point, plane["point"].Vector3());
      COGFORM_TRY_ASSIGN(const Eigen::Vector3d normal, plane["normal"].Vector3());
      if (normal.norm() < 1e-9) return plane["normal"].Fail("must not be zero");
      part.planes.push_back({point, normal.normalized()});
    }
    seg.parts.push_back(std::move(part));
  }
  if (labelled) {
    COGFORM_TRY_ASSIGN(const std::string file, root["face_labels"].String());
    std::filesystem::path lp(file);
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
      return parts[k].Fail("'" + seg.parts[k].name + "' has no faces of the shape: its planes cut nothing off (or no label names it)");
  FitBorderPlanes(shape.mesh, &seg);
  return seg;
}

}  // namespace cogform
