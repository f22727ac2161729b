// Which places lie near a mesh's surface: a dense grid of cells, marked where the surface passes
// within one cell. A point in an unmarked cell is at least one cell from every triangle, so a
// distance query capped there can be answered without searching the mesh. The motion check asks
// millions of such capped queries, most of them far from the other part.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "geometry/mesh.h"

namespace cogform {

class SurfaceMask {
 public:
  // cell_mm: the largest cap a query may have.
  SurfaceMask(const Mesh& mesh, double cell_mm);
  // False only when every triangle is at least cell_mm from p.
  bool Near(const Eigen::Vector3d& p) const;
  double cell_mm() const { return cell_; }

 private:
  size_t Index(int x, int y, int z) const { return (static_cast<size_t>(z) * n_.y() + y) * n_.x() + x; }
  double cell_;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  Eigen::Vector3i n_ = Eigen::Vector3i::Zero();
  std::vector<uint8_t> marked_;
};

}  // namespace cogform
