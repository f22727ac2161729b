#include "geometry/mesh_check.h"

#include <algorithm>
#include <map>
#include <tuple>

namespace cogform {
namespace {

bool HasRepeatedIndex(const std::array<int, 3>& t) {
  return t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
}

bool IsDegenerate(const Mesh& mesh, const std::array<int, 3>& t) {
  if (HasRepeatedIndex(t)) return true;
  const auto& a = mesh.vertices[t[0]];
  Eigen::Vector3d n = (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a);
  return n.norm() <= 1e-14 * std::max(1.0, (mesh.vertices[t[1]] - a).squaredNorm());
}

}  // namespace

uint64_t EdgeKey(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b);
}

EdgeCorners SortedEdgeCorners(const Mesh& mesh) {
  EdgeCorners corners;
  corners.reserve(3 * mesh.triangles.size());
  for (size_t f = 0; f < mesh.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k)
      corners.push_back({EdgeKey(mesh.triangles[f][k], mesh.triangles[f][(k + 1) % 3]), static_cast<uint32_t>(3 * f + k)});
  std::sort(corners.begin(), corners.end());
  return corners;
}

MeshCheck CheckMesh(const Mesh& mesh) { return CheckMesh(mesh, SortedEdgeCorners(mesh)); }

MeshCheck CheckMesh(const Mesh& mesh, const EdgeCorners& corners) {
  MeshCheck check;
  // Zero-area slivers still close the surface; only collapsed index triples carry no edges.
  for (const auto& t : mesh.triangles)
    if (IsDegenerate(mesh, t)) ++check.degenerate_triangles;
  // Per undirected edge: its use count and the sum of its directions (+1 for a < b, -1 for a > b).
  for (size_t i = 0; i < corners.size();) {
    int uses = 0, direction = 0;
    size_t j = i;
    for (; j < corners.size() && corners[j].first == corners[i].first; ++j) {
      const auto& t = mesh.triangles[corners[j].second / 3];
      if (HasRepeatedIndex(t)) continue;
      int k = corners[j].second % 3;
      ++uses, direction += t[k] < t[(k + 1) % 3] ? 1 : -1;
    }
    i = j;
    if (uses == 0) continue;
    if (uses == 1) ++check.boundary_edges;
    else if (uses > 2) ++check.non_manifold_edges;
    else if (direction != 0) ++check.misoriented_edges;
  }
  check.signed_volume = SignedVolume(mesh);
  return check;
}

std::string MeshCheck::Describe() const {
  std::string s;
  auto add = [&](const std::string& part) { s += (s.empty() ? "" : "; ") + part; };
  if (boundary_edges > 0)
    add("the mesh is open: " + std::to_string(boundary_edges) +
        " boundary edges (holes); close them in a mesh editor, an open mesh has no inside");
  if (non_manifold_edges > 0)
    add(std::to_string(non_manifold_edges) + " non-manifold edges (shared by more than two faces)");
  if (misoriented_edges > 0)
    add("faces are not consistently oriented (" + std::to_string(misoriented_edges) + " edges)");
  if (degenerate_triangles > 0) add(std::to_string(degenerate_triangles) + " degenerate triangles");
  if (is_closed() && signed_volume <= 0) add("the mesh is inside out (negative volume)");
  return s.empty() ? "closed, consistently oriented, no degenerate faces" : s;
}

std::string RepairMesh(Mesh* mesh) {
  std::string done;
  // Weld vertices at identical coordinates, then drop the triangles that collapsed. Zero-area
  // triangles with distinct corners stay: removing them would open the surface.
  std::map<std::tuple<double, double, double>, int> first;
  std::vector<int> remap(mesh->vertices.size());
  for (size_t i = 0; i < mesh->vertices.size(); ++i) {
    const auto& v = mesh->vertices[i];
    remap[i] = first.emplace(std::make_tuple(v.x(), v.y(), v.z()), static_cast<int>(i)).first->second;
  }
  for (auto& t : mesh->triangles)
    for (int& k : t) k = remap[k];
  size_t before = mesh->triangles.size();
  mesh->triangles.erase(std::remove_if(mesh->triangles.begin(), mesh->triangles.end(), HasRepeatedIndex),
                        mesh->triangles.end());
  if (mesh->triangles.size() != before)
    done += "dropped " + std::to_string(before - mesh->triangles.size()) + " collapsed triangles";
  if (SignedVolume(*mesh) < 0) {
    for (auto& t : mesh->triangles) std::swap(t[1], t[2]);
    done += std::string(done.empty() ? "" : "; ") + "flipped an inside-out mesh";
  }
  return done;
}

}  // namespace cogform
