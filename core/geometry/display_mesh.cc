#include "geometry/display_mesh.h"

#include <algorithm>
#include <cmath>
#include <limits>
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

std::vector<DisplayLevel> DisplayLevels(const Mesh& mesh, const std::vector<int>& face_part, int part_count,
                                        const std::vector<int>& cells_per_side) {
  const bool segmented = !face_part.empty() && face_part.size() == mesh.triangles.size();
  std::vector<DisplayLevel> levels;
  for (int cells : cells_per_side) {
    DisplayLevel level;
    level.cells_per_side = std::max(0, cells);
    std::vector<int> source;
    Mesh light = level.cells_per_side > 0 ? ClusterVertices(mesh, level.cells_per_side, &source) : mesh;
    if (segmented) {
      std::vector<int> label;
      if (level.cells_per_side > 0)
        for (int f : source) label.push_back(face_part[f]);
      const std::vector<int>& labels = level.cells_per_side > 0 ? label : face_part;
      for (int p = 0; p < part_count; ++p) level.parts.push_back(FacesLabelled(light, labels, p));
      level.body = FacesLabelled(light, labels, -1);
    } else {
      level.parts.resize(std::max(0, part_count));
      level.body = std::move(light);
    }
    levels.push_back(std::move(level));
  }
  return levels;
}

size_t ChooseDisplayLevel(const std::vector<DisplayLevel>& levels, double longest_side_mm, double pixels_per_mm,
                          double max_cell_pixels) {
  // Levels ordered by their cells; the mesh itself is the finest of all.
  auto rank = [&](size_t i) { return levels[i].cells_per_side == 0 ? std::numeric_limits<int>::max() : levels[i].cells_per_side; };
  size_t finest = 0, coarsest_fit = levels.size();
  for (size_t i = 0; i < levels.size(); ++i) {
    if (rank(i) > rank(finest)) finest = i;
    const double cell_pixels = levels[i].cells_per_side == 0 ? 0 : longest_side_mm / levels[i].cells_per_side * pixels_per_mm;
    if (cell_pixels <= max_cell_pixels && (coarsest_fit == levels.size() || rank(i) < rank(coarsest_fit))) coarsest_fit = i;
  }
  return coarsest_fit < levels.size() ? coarsest_fit : finest;
}

}  // namespace cogform
