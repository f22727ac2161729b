#include "geometry/shape_segmentation.h"

#include <algorithm>

namespace cogform {

int ShapeSegmentation::PartOfComponent(int component) const {
  for (size_t k = 0; k < parts.size(); ++k) {
    const ShapePart& p = parts[k];
    if (std::count(p.handles.begin(), p.handles.end(), component) || std::count(p.components.begin(), p.components.end(), component))
      return static_cast<int>(k);
  }
  return -1;
}

bool ShapePart::Contains(const Eigen::Vector3d& p) const {
  return !planes.empty() &&
         std::all_of(planes.begin(), planes.end(), [&](const CutPlane& c) { return (p - c.point).dot(c.normal) >= 0; });
}

int ShapeSegmentation::PartAt(const ExactShape& shape, const Eigen::Vector3d& p) const {
  bool labelled = false;
  for (size_t k = 0; k < parts.size(); ++k) {
    labelled = labelled || parts[k].planes.empty();
    if (parts[k].Contains(p)) return static_cast<int>(k);
  }
  if (!labelled) return -1;
  int face = -1;
  shape.ClosestPoint(p, nullptr, &face);
  int part = face >= 0 && face < static_cast<int>(face_part.size()) ? face_part[face] : -1;
  return part >= 0 && parts[part].planes.empty() ? part : -1;
}

std::vector<int> LabelFacesByPlanes(const Mesh& mesh, const std::vector<ShapePart>& parts) {
  std::vector<int> label(mesh.triangles.size(), -1);
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    Eigen::Vector3d centre = (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3;
    for (size_t k = 0; k < parts.size() && label[f] < 0; ++k)
      if (parts[k].Contains(centre)) label[f] = static_cast<int>(k);
  }
  return label;
}

}  // namespace cogform
