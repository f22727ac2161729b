#include "geometry/mesh_check.h"

#include <algorithm>
#include <map>
#include <tuple>
#include <unordered_map>

namespace cogform {
namespace {

uint64_t EdgeKey(int a, int b) {
  return (static_cast<uint64_t>(std::min(a, b)) << 32) | static_cast<uint32_t>(std::max(a, b));
}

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

MeshCheck CheckMesh(const Mesh& mesh) {
  MeshCheck check;
  // Per undirected edge: use count and the sum of directions (+1 for a<b, -1 for a>b).
  std::unordered_map<uint64_t, std::pair<int, int>> edges;
  edges.reserve(mesh.triangles.size() * 2);
  for (const auto& t : mesh.triangles) {
    // Zero-area slivers still close the surface; only collapsed index triples carry no edges.
    if (IsDegenerate(mesh, t)) ++check.degenerate_triangles;
    if (HasRepeatedIndex(t)) continue;
    for (int k = 0; k < 3; ++k) {
      int a = t[k], b = t[(k + 1) % 3];
      auto& e = edges[EdgeKey(a, b)];
      e.first += 1;
      e.second += a < b ? 1 : -1;
    }
  }
  for (const auto& [key, e] : edges) {
    if (e.first == 1) ++check.boundary_edges;
    else if (e.first > 2) ++check.non_manifold_edges;
    else if (e.second != 0) ++check.misoriented_edges;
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
