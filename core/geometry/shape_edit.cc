#include "geometry/shape_edit.h"

#include <cmath>
#include <string>

#include "util/text_format.h"

namespace cogform {
namespace {

const char* AxisName(int axis) { return axis == 0 ? "x" : axis == 1 ? "y" : "z"; }

std::string Mm(double v) { return Printf("%.1f mm", v); }

}  // namespace

Result<std::array<AxisMap, 3>> ShapeEditMaps(const Box3& loaded, const ShapeEdit& edit) {
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(edit.scale[k]) || edit.scale[k] < 0.1 || edit.scale[k] > 10)
      return MakeError(std::string("shape scale along ") + AxisName(k) + " must be between 0.1 and 10, not " +
                       std::to_string(edit.scale[k]));
  std::array<AxisMap, 3> maps;
  for (int k = 0; k < 3; ++k) maps[k] = AxisMap::Scale(edit.scale[k]);
  for (size_t i = 0; i < edit.slabs.size(); ++i) {
    const SlabStretch& s = edit.slabs[i];
    std::string where = "slab stretch " + std::to_string(i + 1);
    if (s.axis < 0 || s.axis > 2) return MakeError(where + ": the axis must be x, y or z");
    if (!std::isfinite(s.cut_mm) || !std::isfinite(s.amount_mm)) return MakeError(where + ": cut and amount must be finite");
    // The maps are increasing, so the edited box is the loaded box's corners mapped.
    const double near = maps[s.axis](loaded.min[s.axis]), far = maps[s.axis](loaded.max[s.axis]);
    const double extent = far - s.cut_mm;
    if (s.cut_mm <= near || extent <= 0)
      return MakeError(where + ": the cut at " + AxisName(s.axis) + " = " + Mm(s.cut_mm) + " is outside the shape (" +
                       Mm(near) + " to " + Mm(far) + ")");
    if (s.amount_mm <= -0.9 * extent)
      return MakeError(where + ": shortening by " + Mm(-s.amount_mm) + " would fold the shape; the part beyond the cut is only " +
                       Mm(extent) + " long");
    // The same limit as the scale: a stretch to ten times the shape's size along the axis, not
    // to a kilometre (the distance grid would follow it).
    const double size = far - near;
    if (s.amount_mm > 9 * size)
      return MakeError(where + ": lengthening by " + Mm(s.amount_mm) + " would make the shape more than ten times its " +
                       Mm(size) + " along " + AxisName(s.axis));
    maps[s.axis] = maps[s.axis].Then(AxisMap::StretchBeyond(s.cut_mm, (extent + s.amount_mm) / extent));
  }
  return maps;
}

Mesh MapMesh(const Mesh& mesh, const std::array<AxisMap, 3>& maps) {
  Mesh out = mesh;
  for (auto& v : out.vertices)
    for (int k = 0; k < 3; ++k) v[k] = maps[k](v[k]);
  return out;
}

Result<Mesh> ApplyShapeEdit(const Mesh& mesh, const ShapeEdit& edit) {
  auto maps = ShapeEditMaps(BoundingBox(mesh), edit);
  if (!maps) return maps.error();
  return MapMesh(mesh, *maps);
}

}  // namespace cogform
