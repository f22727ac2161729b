// Topology of printed meshes: connected pieces, and faces that cross each other. Used by the
// meshing of the parts (to repair what adaptive meshing crossed) and by the checks.
#pragma once

#include <vector>

#include "geometry/mesh.h"

namespace cogform {

// Pieces of a mesh connected through shared vertices.
int CountPieces(const Mesh& mesh);
// The pieces themselves, each a mesh of its own.
std::vector<Mesh> SplitPieces(const Mesh& mesh);
// Pairs of triangles that cross each other (not sharing a vertex); where each pair is (a corner
// of its first triangle), when asked.
int CountSelfIntersections(const Mesh& mesh, Eigen::Vector3d* first, std::vector<Eigen::Vector3d>* where = nullptr);
// Whether two triangles intersect (Moller 1997), coplanar ones by their edges and corners.
bool TrianglesIntersect(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, const Eigen::Vector3d& a2,
                        const Eigen::Vector3d& b0, const Eigen::Vector3d& b1, const Eigen::Vector3d& b2);

}  // namespace cogform
