#include "geometry/display_mesh.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <unordered_map>

namespace cogform {

Mesh ClusterVertices(const Mesh& mesh, int cells_per_side, std::vector<int>* source_faces) {
  if (source_faces) source_faces->clear();
  Box3 box = BoundingBox(mesh);
  if (box.empty() || cells_per_side < 1) {
    if (source_faces)
      for (size_t f = 0; f < mesh.triangles.size(); ++f) source_faces->push_back(static_cast<int>(f));
    return mesh;
  }
  double cell = std::max(box.size().maxCoeff(), 1e-9) / cells_per_side;
  // Each cell's vertex is the mean of the vertices that fall into it.
  std::unordered_map<long long, int> index;
  std::vector<int> remap(mesh.vertices.size());
  std::vector<Eigen::Vector3d> sums;
  std::vector<int> counts;
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    Eigen::Vector3d q = ((mesh.vertices[i] - box.min) / cell).array().floor();
    long long key = (static_cast<long long>(q.x()) * (cells_per_side + 1) + static_cast<long long>(q.y())) *
                        (cells_per_side + 1) + static_cast<long long>(q.z());
    auto [it, is_new] = index.emplace(key, static_cast<int>(sums.size()));
    if (is_new) sums.push_back(Eigen::Vector3d::Zero()), counts.push_back(0);
    sums[it->second] += mesh.vertices[i];
    counts[it->second]++;
    remap[i] = it->second;
  }
  Mesh out;
  for (size_t k = 0; k < sums.size(); ++k) out.vertices.push_back(sums[k] / counts[k]);
  std::set<std::array<int, 3>> seen;
  for (size_t source = 0; source < mesh.triangles.size(); ++source) {
    const auto& t = mesh.triangles[source];
    std::array<int, 3> f = {remap[t[0]], remap[t[1]], remap[t[2]]};
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) continue;
    // The same face twice (after merging) is drawn once.
    std::array<int, 3> key = f;
    std::rotate(key.begin(), std::min_element(key.begin(), key.end()), key.end());
    if (!seen.insert(key).second) continue;
    out.triangles.push_back(f);
    if (source_faces) source_faces->push_back(static_cast<int>(source));
  }
  return out;
}

Mesh FacesLabelled(const Mesh& mesh, const std::vector<int>& face_label, int label) {
  Mesh out;
  std::vector<int> index(mesh.vertices.size(), -1);
  for (size_t f = 0; f < mesh.triangles.size() && f < face_label.size(); ++f) {
    if (face_label[f] != label) continue;
    std::array<int, 3> t;
    for (int k = 0; k < 3; ++k) {
      int& v = index[mesh.triangles[f][k]];
      if (v < 0) v = static_cast<int>(out.vertices.size()), out.vertices.push_back(mesh.vertices[mesh.triangles[f][k]]);
      t[k] = v;
    }
    out.triangles.push_back(t);
  }
  return out;
}

}  // namespace cogform
