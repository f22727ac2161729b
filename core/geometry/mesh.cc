#include "geometry/mesh.h"

#include <cmath>

namespace cogform {

Box3 BoundingBox(const Mesh& mesh) {
  Box3 box;
  for (const auto& v : mesh.vertices) box.Extend(v);
  return box;
}

Box3 TransformedBox(const Box3& box, const Eigen::Isometry3d& pose, double pad) {
  Box3 out;
  for (int c = 0; c < 8; ++c)
    out.Extend(pose * Eigen::Vector3d((c & 1) ? box.max.x() : box.min.x(), (c & 2) ? box.max.y() : box.min.y(),
                                      (c & 4) ? box.max.z() : box.min.z()));
  out.min -= Eigen::Vector3d::Constant(pad);
  out.max += Eigen::Vector3d::Constant(pad);
  return out;
}

bool RayCrossesTriangle(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, const Eigen::Vector3d& a,
                        const Eigen::Vector3d& b, const Eigen::Vector3d& c, double* t) {
  Eigen::Vector3d e1 = b - a, e2 = c - a;
  Eigen::Vector3d p = direction.cross(e2);
  double det = e1.dot(p);
  if (std::abs(det) < 1e-14) return false;
  Eigen::Vector3d s = origin - a;
  double u = s.dot(p) / det;
  if (u < 0 || u > 1) return false;
  Eigen::Vector3d q = s.cross(e1);
  double v = direction.dot(q) / det;
  if (v < 0 || u + v > 1) return false;
  *t = e2.dot(q) / det;
  return *t > 0;
}

void AddToFingerprint(const Mesh& mesh, Fingerprint* f) {
  for (const auto& v : mesh.vertices) f->Add(v.data(), 3 * sizeof(double));
  for (const auto& t : mesh.triangles) f->Add(t.data(), 3 * sizeof(int));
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

double SurfaceArea(const Mesh& mesh) {
  double area = 0;
  for (const auto& t : mesh.triangles)
    area += 0.5 * (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]).norm();
  return area;
}

void TransformMesh(const Eigen::Matrix3d& rotation, double scale,
                   const Eigen::Vector3d& translation, Mesh* mesh) {
  for (auto& v : mesh->vertices) v = rotation * v * scale + translation;
}

}  // namespace cogform
