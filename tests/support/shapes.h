// Analytic test shapes as meshes: an axis-aligned box, a sphere (subdivided octahedron) and a
// prism (a simple polygon in the x-z plane extruded along y).
#pragma once

#include <cmath>
#include <map>
#include <vector>

#include "geometry/mesh.h"

namespace cogform::testing {

inline Mesh MakeBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  Mesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (auto& f : q) {
    m.triangles.push_back({f[0], f[1], f[2]});
    m.triangles.push_back({f[0], f[2], f[3]});
  }
  return m;
}

inline Mesh MakeSphere(double radius, int subdivisions, const Eigen::Vector3d& centre = Eigen::Vector3d::Zero()) {
  Mesh m;
  m.vertices = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  m.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> mid;
    auto middle = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      m.vertices.push_back((m.vertices[a] + m.vertices[b]).normalized());
      return mid[key] = static_cast<int>(m.vertices.size()) - 1;
    };
    std::vector<std::array<int, 3>> next;
    for (auto t : m.triangles) {
      int ab = middle(t[0], t[1]), bc = middle(t[1], t[2]), ca = middle(t[2], t[0]);
      next.push_back({t[0], ab, ca});
      next.push_back({ab, t[1], bc});
      next.push_back({ca, bc, t[2]});
      next.push_back({ab, bc, ca});
    }
    m.triangles = next;
  }
  for (auto& v : m.vertices) v = v.normalized() * radius + centre;
  return m;
}

// A closed prism: the simple polygon xz (counter-clockwise seen from -y, x right and z up)
// extruded from y = -half_width to +half_width; the caps are ear-clipped, so it may be concave.
inline Mesh MakePrism(const std::vector<Eigen::Vector2d>& xz, double half_width) {
  Mesh m;
  const int n = static_cast<int>(xz.size());
  for (double y : {-half_width, half_width})
    for (const auto& p : xz) m.vertices.emplace_back(p.x(), y, p.y());
  auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  };
  std::vector<int> left(n);
  for (int i = 0; i < n; ++i) left[i] = i;
  while (left.size() > 2) {
    const int k = static_cast<int>(left.size());
    bool clipped = false;
    for (int i = 0; i < k && !clipped; ++i) {
      int a = left[(i + k - 1) % k], b = left[i], c = left[(i + 1) % k];
      if (cross(xz[a], xz[b], xz[c]) <= 1e-12) continue;  // reflex or flat corner
      bool empty = true;
      for (int v : left) {
        if (v == a || v == b || v == c) continue;
        if (cross(xz[a], xz[b], xz[v]) >= 0 && cross(xz[b], xz[c], xz[v]) >= 0 && cross(xz[c], xz[a], xz[v]) >= 0) empty = false;
      }
      if (!empty) continue;
      // Seen from -y the polygon runs counter-clockwise, so (a, b, c) faces -y, out of the cap.
      m.triangles.push_back({a, b, c});
      m.triangles.push_back({n + a, n + c, n + b});
      left.erase(left.begin() + i);
      clipped = true;
    }
    if (!clipped) break;  // not simple: the caps stay open and the mesh check says so
  }
  for (int i = 0; i < n; ++i) {
    int j = (i + 1) % n;
    m.triangles.push_back({i, n + j, j});
    m.triangles.push_back({i, n + i, n + j});
  }
  return m;
}

}  // namespace cogform::testing
