#include "fabrication/mesh_topology.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numeric>
#include <unordered_map>

namespace cogform {

// The connected surfaces of a mesh, each a mesh of its own.
std::vector<Mesh> SplitSurfaces(const Mesh& mesh) {
  std::vector<int> parent(mesh.vertices.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int i) { return parent[i] == i ? i : parent[i] = find(parent[i]); };
  for (const auto& t : mesh.triangles)
    for (int k = 1; k < 3; ++k) {
      int a = find(t[0]), b = find(t[k]);
      if (a != b) parent[b] = a;
    }
  std::unordered_map<int, int> piece_of_root;
  std::vector<Mesh> pieces;
  std::vector<int> local(mesh.vertices.size(), -1);
  for (const auto& t : mesh.triangles) {
    int r = find(t[0]);
    auto it = piece_of_root.emplace(r, static_cast<int>(pieces.size())).first;
    if (it->second == static_cast<int>(pieces.size())) pieces.emplace_back();
    Mesh& m = pieces[it->second];
    std::array<int, 3> tri;
    for (int k = 0; k < 3; ++k) {
      if (local[t[k]] < 0) local[t[k]] = static_cast<int>(m.vertices.size()), m.vertices.push_back(mesh.vertices[t[k]]);
      tri[k] = local[t[k]];
    }
    m.triangles.push_back(tri);
  }
  return pieces;
}

namespace {

// Crossings of the ray from p along +x with a closed surface: odd inside. The ray is tilted off
// the axes a little so that it does not run along edges of voxel-made meshes.
bool Inside(const Mesh& surface, const Eigen::Vector3d& p) {
  const Eigen::Vector3d dir = Eigen::Vector3d(1, 0.0001234, 0.0002345).normalized();
  int crossings = 0;
  double t;
  for (const auto& tri : surface.triangles)
    crossings += RayCrossesTriangle(p, dir, surface.vertices[tri[0]], surface.vertices[tri[1]], surface.vertices[tri[2]], &t);
  return crossings % 2 == 1;
}

}  // namespace

std::vector<Mesh> SplitPieces(const Mesh& mesh) {
  // A solid piece is an outer surface and the surfaces of the cavities inside it (a hollow shell
  // is one piece with two surfaces): each inward-facing surface goes with the smallest outward
  // one around it.
  std::vector<Mesh> surfaces = SplitSurfaces(mesh);
  std::vector<int> outer;
  std::vector<double> volume(surfaces.size());
  for (size_t k = 0; k < surfaces.size(); ++k) {
    volume[k] = SignedVolume(surfaces[k]);
    if (volume[k] > 0) outer.push_back(static_cast<int>(k));
  }
  std::vector<Mesh> pieces;
  std::vector<int> piece_of(surfaces.size(), -1);
  for (int k : outer) piece_of[k] = static_cast<int>(pieces.size()), pieces.push_back(surfaces[k]);
  for (size_t k = 0; k < surfaces.size(); ++k) {
    if (volume[k] > 0) continue;
    int best = -1;
    for (int o : outer)
      if (Inside(surfaces[o], surfaces[k].vertices[0]) && (best < 0 || volume[o] < volume[best])) best = o;
    if (best < 0) {
      piece_of[k] = static_cast<int>(pieces.size()), pieces.push_back(surfaces[k]);  // a loose inside-out surface
      continue;
    }
    Mesh& into = pieces[piece_of[best]];
    int base = static_cast<int>(into.vertices.size());
    into.vertices.insert(into.vertices.end(), surfaces[k].vertices.begin(), surfaces[k].vertices.end());
    for (const auto& t : surfaces[k].triangles) into.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  return pieces;
}

bool IsLooseCrumb(const Mesh& piece, double v, double largest_volume, bool holds_something, double min_wall_mm) {
  if (v >= largest_volume) return false;
  if (v < 1.0) return true;
  return !holds_something && (v < 0.002 * largest_volume || 2 * v < min_wall_mm * SurfaceArea(piece));
}

int CountPieces(const Mesh& mesh) { return static_cast<int>(SplitPieces(mesh).size()); }

bool TrianglesIntersect(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, const Eigen::Vector3d& a2,
                        const Eigen::Vector3d& b0, const Eigen::Vector3d& b1, const Eigen::Vector3d& b2) {
  // Separating axes: both normals, the nine edge cross products, and (for coplanar pairs) each
  // normal crossed with the other triangle's edges.
  const Eigen::Vector3d A[3] = {a0, a1, a2}, B[3] = {b0, b1, b2};
  Eigen::Vector3d ea[3] = {a1 - a0, a2 - a1, a0 - a2}, eb[3] = {b1 - b0, b2 - b1, b0 - b2};
  Eigen::Vector3d na = ea[0].cross(ea[1]), nb = eb[0].cross(eb[1]);
  double scale = std::max({ea[0].squaredNorm(), ea[1].squaredNorm(), eb[0].squaredNorm(), eb[1].squaredNorm()});
  // Touching is not crossing: on the edge axes a margin of a millionth of the triangles' size
  // separates; on the normals only a real gap does (coplanar triangles overlap there in a point).
  auto separates = [&](const Eigen::Vector3d& axis, bool strict = false) {
    double len = axis.norm();
    if (len < 1e-12 * scale) return false;
    double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
    for (int k = 0; k < 3; ++k) {
      double pa = A[k].dot(axis) / len, pb = B[k].dot(axis) / len;
      amin = std::min(amin, pa), amax = std::max(amax, pa), bmin = std::min(bmin, pb), bmax = std::max(bmax, pb);
    }
    double eps = (strict ? -1e-9 : 1e-6) * std::sqrt(scale);
    return amax <= bmin + eps || bmax <= amin + eps;
  };
  if (separates(na, true) || separates(nb, true)) return false;
  for (const auto& x : ea)
    for (const auto& y : eb) {
      Eigen::Vector3d axis = x.cross(y);
      // Coplanar triangles: an edge cross product along the normal is the normal again.
      bool along_normal = axis.cross(na).norm() <= 1e-9 * axis.norm() * na.norm();
      if (separates(axis, along_normal)) return false;
    }
  for (const auto& x : eb)
    if (separates(na.cross(x))) return false;
  for (const auto& x : ea)
    if (separates(nb.cross(x))) return false;
  return true;
}

int CountSelfIntersections(const Mesh& mesh, Eigen::Vector3d* first, std::vector<Eigen::Vector3d>* where) {
  size_t n = mesh.triangles.size();
  if (n < 2) return 0;
  double edge = 0;
  for (const auto& t : mesh.triangles) edge += (mesh.vertices[t[0]] - mesh.vertices[t[1]]).norm();
  double cell = std::max(1e-6, 2 * edge / n);
  std::vector<Box3> boxes(n);
  std::unordered_map<uint64_t, std::vector<int>> cells;
  auto cell_of = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector3i(static_cast<int>(std::floor(p.x() / cell)), static_cast<int>(std::floor(p.y() / cell)),
                           static_cast<int>(std::floor(p.z() / cell)));
  };
  auto key = [](const Eigen::Vector3i& c) {
    return (static_cast<uint64_t>(c.x() & 0x1fffff) << 42) | (static_cast<uint64_t>(c.y() & 0x1fffff) << 21) |
           static_cast<uint64_t>(c.z() & 0x1fffff);
  };
  for (size_t i = 0; i < n; ++i) {
    const auto& t = mesh.triangles[i];
    for (int k = 0; k < 3; ++k) boxes[i].Extend(mesh.vertices[t[k]]);
    Eigen::Vector3i lo = cell_of(boxes[i].min), hi = cell_of(boxes[i].max);
    for (int x = lo.x(); x <= hi.x(); ++x)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int z = lo.z(); z <= hi.z(); ++z) cells[key(Eigen::Vector3i(x, y, z))].push_back(static_cast<int>(i));
  }
  int count = 0;
  for (const auto& [k, list] : cells)
    for (size_t u = 0; u < list.size(); ++u)
      for (size_t v = u + 1; v < list.size(); ++v) {
        int i = list[u], j = list[v];
        const auto &ti = mesh.triangles[i], &tj = mesh.triangles[j];
        bool shared = false;
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) shared |= ti[a] == tj[b];
        if (shared) continue;
        const Box3 &bi = boxes[i], &bj = boxes[j];
        if ((bi.max.array() < bj.min.array()).any() || (bj.max.array() < bi.min.array()).any()) continue;
        // Tested in the one cell that holds the corner where the boxes start to overlap.
        if (key(cell_of(bi.min.cwiseMax(bj.min))) != k) continue;
        if (TrianglesIntersect(mesh.vertices[ti[0]], mesh.vertices[ti[1]], mesh.vertices[ti[2]], mesh.vertices[tj[0]],
                               mesh.vertices[tj[1]], mesh.vertices[tj[2]])) {
          if (count == 0 && first) *first = mesh.vertices[ti[0]];
          if (where) where->push_back(mesh.vertices[ti[0]]);
          ++count;
        }
      }
  return count;
}

}  // namespace cogform
