// Topology of printed meshes: connected pieces, and faces that cross each other. Used by the
// meshing of the parts (to repair what adaptive meshing crossed) and by the checks.
#pragma once

#include <vector>

#include "geometry/mesh.h"

namespace cogform {

// The solid pieces of a mesh: each outer surface with the surfaces of the cavities inside it
// (a hollow shell is one piece of two surfaces), each a mesh of its own; and their number.
std::vector<Mesh> SplitPieces(const Mesh& mesh);
int CountPieces(const Mesh& mesh);
// Whether a piece that cutaways cut off a part is a crumb to drop rather than a piece for the
// check to report: under 1 mm^3, or holding nothing and either under 0.2 % of the part's largest
// piece or thinner on average (2 V / A) than a printable wall (the skin left over a wheel that sits
// against the side). The largest piece is never one.
bool IsLooseCrumb(const Mesh& piece, double volume, double largest_volume, bool holds_something, double min_wall_mm);
// The connected surfaces (through shared vertices), each a mesh of its own.
std::vector<Mesh> SplitSurfaces(const Mesh& mesh);
// Pairs of triangles that cross each other (not sharing a vertex); where each pair is (a corner
// of its first triangle), when asked.
int CountSelfIntersections(const Mesh& mesh, Eigen::Vector3d* first, std::vector<Eigen::Vector3d>* where = nullptr);
// Whether two triangles intersect (Moller 1997), coplanar ones by their edges and corners.
bool TrianglesIntersect(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, const Eigen::Vector3d& a2,
                        const Eigen::Vector3d& b0, const Eigen::Vector3d& b1, const Eigen::Vector3d& b2);

}  // namespace cogform
