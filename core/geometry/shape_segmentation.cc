#include "geometry/shape_segmentation.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <Eigen/Eigenvalues>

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

std::vector<CutPlane> ShapePart::SolverPlanes() const {
  if (!planes.empty() || !border_plane) return planes;
  return {*border_plane};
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

void FitBorderPlanes(const Mesh& mesh, ShapeSegmentation* seg) {
  // Each edge with its faces; a border edge has faces of two different labels.
  std::map<std::pair<int, int>, std::vector<int>> edge_faces;
  for (size_t f = 0; f < mesh.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      int a = mesh.triangles[f][k], b = mesh.triangles[f][(k + 1) % 3];
      edge_faces[{std::min(a, b), std::max(a, b)}].push_back(static_cast<int>(f));
    }
  for (size_t p = 0; p < seg->parts.size(); ++p) {
    ShapePart& part = seg->parts[p];
    part.border_plane.reset();
    if (!part.planes.empty()) continue;
    // Border points weighted by edge length, and the part's own centre (by face area).
    std::vector<std::pair<Eigen::Vector3d, double>> border;
    for (const auto& [edge, faces] : edge_faces) {
      if (faces.size() != 2) continue;
      int mine = (seg->face_part[faces[0]] == static_cast<int>(p)) + (seg->face_part[faces[1]] == static_cast<int>(p));
      if (mine != 1) continue;
      const Eigen::Vector3d &a = mesh.vertices[edge.first], &b = mesh.vertices[edge.second];
      border.push_back({0.5 * (a + b), (b - a).norm()});
    }
    Eigen::Vector3d inside = Eigen::Vector3d::Zero();
    double area = 0;
    for (size_t f = 0; f < mesh.triangles.size(); ++f) {
      if (seg->face_part[f] != static_cast<int>(p)) continue;
      const auto& t = mesh.triangles[f];
      double a = 0.5 * (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]).norm();
      inside += a * (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3, area += a;
    }
    double weight = 0;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const auto& [q, w] : border) centre += w * q, weight += w;
    if (border.size() < 3 || weight <= 0 || area <= 0) continue;
    centre /= weight, inside /= area;
    Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
    for (const auto& [q, w] : border) spread += w * (q - centre) * (q - centre).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(spread / weight);
    // Eigenvalues ascending: the smallest is the mean squared distance off the plane, the
    // other two the border's spread within it.
    double off = std::sqrt(std::max(0.0, eig.eigenvalues()[0]));
    double radius = std::sqrt(std::max(0.0, eig.eigenvalues()[1] + eig.eigenvalues()[2]));
    if (radius <= 0 || off > 0.1 * radius) continue;
    Eigen::Vector3d normal = eig.eigenvectors().col(0).normalized();
    if (normal.dot(inside - centre) < 0) normal = -normal;
    part.border_plane = CutPlane{centre, normal};
  }
}

}  // namespace cogform
