#include "geometry/mesh.h"

namespace cogform {

Box3 BoundingBox(const Mesh& mesh) {
  Box3 box;
  for (const auto& v : mesh.vertices) box.Extend(v);
  return box;
}

double SignedVolume(const Mesh& mesh) {
  double volume = 0;
  for (const auto& t : mesh.triangles) {
    const auto& a = mesh.vertices[t[0]];
    const auto& b = mesh.vertices[t[1]];
    const auto& c = mesh.vertices[t[2]];
    volume += a.dot(b.cross(c)) / 6.0;
  }
  return volume;
}

void TransformMesh(const Eigen::Matrix3d& rotation, double scale,
                   const Eigen::Vector3d& translation, Mesh* mesh) {
  for (auto& v : mesh->vertices) v = rotation * v * scale + translation;
}

}  // namespace cogform
