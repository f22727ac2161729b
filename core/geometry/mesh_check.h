// Validation of a target shape before any grid is built: OpenVDB 10 silently classifies the
// interior of a mesh with a hole as outside, so open meshes must be caught here.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "geometry/mesh.h"
#include "util/result.h"

namespace cogform {

struct MeshCheck {
  int boundary_edges = 0;        // edges used by one triangle: the mesh has holes
  int non_manifold_edges = 0;    // edges used by more than two triangles
  int misoriented_edges = 0;     // edges whose two triangles traverse it the same way
  int degenerate_triangles = 0;  // repeated index or zero area
  double signed_volume = 0;      // mm^3, negative when the faces point inwards

  bool is_closed() const { return boundary_edges == 0 && non_manifold_edges == 0; }
  bool is_consistently_oriented() const { return misoriented_edges == 0; }
  bool is_valid_solid() const {
    return is_closed() && is_consistently_oriented() && signed_volume > 0;
  }
  // Plain words for the user, e.g. "the mesh is open: 12 boundary edges (holes)".
  std::string Describe() const;
};

// An undirected edge's two vertex ids as one key (the smaller in the high half).
uint64_t EdgeKey(int a, int b);
// Every face corner as (EdgeKey of the edge from corner k to corner k + 1 of face f, 3 f + k),
// sorted: the faces on the sides of each edge come next to each other. Sorting beats a hash map
// of edges several times on the export's meshes (a million corners).
using EdgeCorners = std::vector<std::pair<uint64_t, uint32_t>>;
EdgeCorners SortedEdgeCorners(const Mesh& mesh);

MeshCheck CheckMesh(const Mesh& mesh);
// The same with the mesh's SortedEdgeCorners, for a caller that needs them for more.
MeshCheck CheckMesh(const Mesh& mesh, const EdgeCorners& corners);

// Drops degenerate triangles and flips an inside-out mesh. Returns what was repaired.
std::string RepairMesh(Mesh* mesh);

}  // namespace cogform
