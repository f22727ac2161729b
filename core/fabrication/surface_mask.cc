#include "fabrication/surface_mask.h"

#include <algorithm>
#include <cmath>

namespace cogform {

namespace {

// Cells are marked at points sampled on each triangle no farther than a cell apart, so every
// point of a triangle has a sample within one cell of its own cell; growing the marks by two
// cells then covers every cell within one cell of the surface.
constexpr int kGrow = 2;

}  // namespace

SurfaceMask::SurfaceMask(const Mesh& mesh, double cell_mm) : cell_(cell_mm) {
  if (mesh.triangles.empty() || !(cell_mm > 0)) return;
  Box3 box = BoundingBox(mesh);
  origin_ = box.min - Eigen::Vector3d::Constant((kGrow + 1) * cell_);
  Eigen::Vector3d span = box.size() + Eigen::Vector3d::Constant(2 * (kGrow + 1) * cell_);
  for (int k = 0; k < 3; ++k) n_[k] = std::max(1, static_cast<int>(std::ceil(span[k] / cell_)));
  marked_.assign(static_cast<size_t>(n_.x()) * n_.y() * n_.z(), 0);
  auto mark = [&](const Eigen::Vector3d& p) {
    Eigen::Vector3d c = (p - origin_) / cell_;
    int x = std::clamp(static_cast<int>(c.x()), 0, n_.x() - 1), y = std::clamp(static_cast<int>(c.y()), 0, n_.y() - 1),
        z = std::clamp(static_cast<int>(c.z()), 0, n_.z() - 1);
    marked_[Index(x, y, z)] = 1;
  };
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    int steps = std::max(1, static_cast<int>(std::ceil(longest / cell_)));
    for (int i = 0; i <= steps; ++i)
      for (int j = 0; i + j <= steps; ++j) mark(a + (b - a) * (double(i) / steps) + (c - a) * (double(j) / steps));
  }
  // Grow the marks along each axis in turn (a box of 2 kGrow + 1 cells).
  std::vector<uint8_t> grown(marked_.size());
  for (int axis = 0; axis < 3; ++axis) {
    std::fill(grown.begin(), grown.end(), 0);
    for (int z = 0; z < n_.z(); ++z)
      for (int y = 0; y < n_.y(); ++y)
        for (int x = 0; x < n_.x(); ++x) {
          if (!marked_[Index(x, y, z)]) continue;
          Eigen::Vector3i at(x, y, z);
          for (int d = -kGrow; d <= kGrow; ++d) {
            Eigen::Vector3i q = at;
            q[axis] += d;
            if (q[axis] >= 0 && q[axis] < n_[axis]) grown[Index(q.x(), q.y(), q.z())] = 1;
          }
        }
    marked_.swap(grown);
  }
}

bool SurfaceMask::Near(const Eigen::Vector3d& p) const {
  if (marked_.empty()) return false;
  Eigen::Vector3d c = (p - origin_) / cell_;
  // Outside the grid is more than kGrow cells from the mesh's box.
  if ((c.array() < 0).any() || !(c.array() < n_.cast<double>().array()).all()) return false;
  return marked_[Index(static_cast<int>(c.x()), static_cast<int>(c.y()), static_cast<int>(c.z()))] != 0;
}

}  // namespace cogform
