#include "geometry/shape_edit.h"

#include <cmath>
#include <string>

#include "util/text_format.h"

namespace cogform {
namespace {

const char* AxisName(int axis) { return axis == 0 ? "x" : axis == 1 ? "y" : "z"; }

std::string Mm(double v) { return Printf("%.1f mm", v); }

}  // namespace

Result<Mesh> ApplyShapeEdit(const Mesh& mesh, const ShapeEdit& edit) {
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(edit.scale[k]) || edit.scale[k] < 0.1 || edit.scale[k] > 10)
      return MakeError(std::string("shape scale along ") + AxisName(k) + " must be between 0.1 and 10, not " +
                       std::to_string(edit.scale[k]));
  Mesh out = mesh;
  for (auto& v : out.vertices) v = v.cwiseProduct(edit.scale);
  for (size_t i = 0; i < edit.slabs.size(); ++i) {
    const SlabStretch& s = edit.slabs[i];
    std::string where = "slab stretch " + std::to_string(i + 1);
    if (s.axis < 0 || s.axis > 2) return MakeError(where + ": the axis must be x, y or z");
    if (!std::isfinite(s.cut_mm) || !std::isfinite(s.amount_mm)) return MakeError(where + ": cut and amount must be finite");
    Box3 box = BoundingBox(out);
    double far = box.max[s.axis], extent = far - s.cut_mm;
    if (s.cut_mm <= box.min[s.axis] || extent <= 0)
      return MakeError(where + ": the cut at " + AxisName(s.axis) + " = " + Mm(s.cut_mm) + " is outside the shape (" +
                       Mm(box.min[s.axis]) + " to " + Mm(far) + ")");
    if (s.amount_mm <= -0.9 * extent)
      return MakeError(where + ": shortening by " + Mm(-s.amount_mm) + " would fold the shape; the part beyond the cut is only " +
                       Mm(extent) + " long");
    // The same limit as the scale: a stretch to ten times the shape's size along the axis, not
    // to a kilometre (the distance grid would follow it).
    double size = box.max[s.axis] - box.min[s.axis];
    if (s.amount_mm > 9 * size)
      return MakeError(where + ": lengthening by " + Mm(s.amount_mm) + " would make the shape more than ten times its " +
                       Mm(size) + " along " + AxisName(s.axis));
    double factor = (extent + s.amount_mm) / extent;
    for (auto& v : out.vertices)
      if (v[s.axis] > s.cut_mm) v[s.axis] = s.cut_mm + (v[s.axis] - s.cut_mm) * factor;
  }
  return out;
}

}  // namespace cogform
