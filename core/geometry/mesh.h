// A triangle mesh in millimetres, the target shape as cogform sees it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "util/fingerprint.h"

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

// The box around a box moved by a pose, grown by pad on every side.
Box3 TransformedBox(const Box3& box, const Eigen::Isometry3d& pose, double pad = 0);

// Where a ray origin + t * direction (direction need not be unit) crosses the triangle abc ahead
// of its origin (Moller-Trumbore): true and t when it does, false when it misses or t <= 0.
bool RayCrossesTriangle(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, const Eigen::Vector3d& a,
                        const Eigen::Vector3d& b, const Eigen::Vector3d& c, double* t);

// Adds the mesh's vertex and triangle bytes: equal meshes, equal fingerprints.
void AddToFingerprint(const Mesh& mesh, Fingerprint* f);

// Signed volume (mm^3): positive when the faces are oriented outwards.
double SignedVolume(const Mesh& mesh);
// Surface area (mm^2).
double SurfaceArea(const Mesh& mesh);

// Applies p -> rotation * p * scale + translation to every vertex.
void TransformMesh(const Eigen::Matrix3d& rotation, double scale,
                   const Eigen::Vector3d& translation, Mesh* mesh);

}  // namespace cogform
