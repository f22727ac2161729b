// A triangle mesh in millimetres, the target shape as cogform sees it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace cogform {

struct Mesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;  // indices into vertices, counter-clockwise outside
};

struct Box3 {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(1e300);
  Eigen::Vector3d max = Eigen::Vector3d::Constant(-1e300);
  bool empty() const { return (min.array() > max.array()).any(); }
  Eigen::Vector3d size() const { return max - min; }
  Eigen::Vector3d center() const { return 0.5 * (min + max); }
  void Extend(const Eigen::Vector3d& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
};

Box3 BoundingBox(const Mesh& mesh);

// Signed volume (mm^3): positive when the faces are oriented outwards.
double SignedVolume(const Mesh& mesh);

// Applies p -> rotation * p * scale + translation to every vertex.
void TransformMesh(const Eigen::Matrix3d& rotation, double scale,
                   const Eigen::Vector3d& translation, Mesh* mesh);

}  // namespace cogform
