// Plane polygons for printable component profiles (mm): areas, simplification, ear-clipping
// triangulation, and the closed prisms and lofts built from them.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <functional>
#include <vector>

#include "geometry/mesh.h"
#include "util/result.h"

namespace cogform {

using Polygon2 = std::vector<Eigen::Vector2d>;  // a simple closed polygon, last point not repeated

double SignedArea(const Polygon2& p);  // positive counter-clockwise
// Douglas-Peucker on a closed polygon: no point of the original is farther than tolerance.
Polygon2 Simplify(const Polygon2& p, double tolerance);
// The same on an open chain: both ends are kept.
std::vector<Eigen::Vector2d> SimplifyChain(const std::vector<Eigen::Vector2d>& chain, double tolerance);
// Triangles (indices into p) of a simple counter-clockwise polygon, by ear clipping.
Result<std::vector<std::array<int, 3>>> Triangulate(const Polygon2& p);
// A circle of radius r with enough sides that the chord error stays within tolerance.
Polygon2 CircleOutline(double r, double tolerance, int min_sides = 12);
int SidesFor(double r, double tolerance, int min_sides = 12);

// A closed prism: the outline (counter-clockwise, in the frame's x-y plane) between z0 and z1.
Result<Mesh> ExtrudeOutline(const Polygon2& outline, const Eigen::Isometry3d& frame, double z0, double z1);
// A closed solid between two placements of one outline: map(point, 0) and map(point, 1) are where
// a profile point lies on the first and the second face (e.g. a bevel gear's two back cones). The
// map must keep the outline simple on both faces and put face 1 on the +z side of face 0.
Result<Mesh> LoftOutline(const Polygon2& outline,
                         const std::function<Eigen::Vector3d(const Eigen::Vector2d&, int face)>& map);
// A closed solid of revolution about the frame's z axis: profile is a simple counter-clockwise
// polygon in the (r, z) half-plane (r >= 0); points with r = 0 lie on the axis and become one vertex.
Result<Mesh> RevolveProfile(const Polygon2& profile, const Eigen::Isometry3d& frame, int segments);
// The exact signed distance (mm, negative inside) from a point at radius r >= 0 and height z to
// that solid of revolution (the round one, not its mesh): the distance in the (r, z) half-plane
// to the profile's edges, leaving out the edges on the axis (they are no surface).
double RevolvedDistance(const Polygon2& profile, double r, double z);
// Signed distances (negative inside) from the points (x0 + i, y0 + j) of the unit lattice,
// 0 <= i < nx and 0 <= j < ny, to the simple polygon p (either orientation, in lattice units):
// exact where below band in magnitude, +-band beyond it. Row-major (j * nx + i). Each edge visits
// only the lattice points within band of it, so the cost is the outline's length times the band,
// not the lattice's size times the edges.
std::vector<float> PolygonDistanceRaster(const Polygon2& p, int x0, int y0, int nx, int ny, double band);
// Concatenates meshes that do not overlap (one closed mesh each) into one mesh.
void AppendMesh(const Mesh& add, Mesh* into);

}  // namespace cogform
