#include "geometry/sdf_grid.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/MeshToVolume.h>

#include <algorithm>
#include <limits>

#include "geometry/mesh_check.h"

namespace cogform {

Result<SdfGrid> SdfGrid::Build(const Mesh& mesh, const SdfGridOptions& options) {
  MeshCheck check = CheckMesh(mesh);
  if (!check.is_closed())
    return MakeError("cannot build a distance field: " + check.Describe());
  Box3 box = BoundingBox(mesh);
  double voxel = options.voxel_size_mm > 0
                     ? options.voxel_size_mm
                     : box.size().maxCoeff() / std::max(8, options.max_voxels_per_side);
  if (!(voxel > 0)) return MakeError("cannot build a distance field: the mesh is flat or empty");

  SdfGrid grid;
  grid.voxel_ = voxel;
  try {
    openvdb::initialize();
    auto xform = openvdb::math::Transform::createLinearTransform(voxel);
    std::vector<openvdb::Vec3s> points;
    points.reserve(mesh.vertices.size());
    for (const auto& v : mesh.vertices) points.emplace_back(v.x(), v.y(), v.z());  // world space, mm
    std::vector<openvdb::Vec3I> triangles;
    triangles.reserve(mesh.triangles.size());
    for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
    std::vector<openvdb::Vec4I> quads;
    // The exterior is kept to a quarter of the shape's size and 32 voxels at most, so a small
    // shape does not get a band (and a dense copy) of millions of voxels.
    double pad = std::min({options.exterior_margin_mm, 0.25 * box.size().maxCoeff(), 32 * voxel});
    float exterior = static_cast<float>(pad / voxel + 2);
    float interior = std::numeric_limits<float>::max();  // true distances all the way in
    auto vdb = openvdb::tools::meshToSignedDistanceField<openvdb::FloatGrid>(
        *xform, points, triangles, quads, exterior, interior);

    // Dense copy over the bounding box grown by the exterior margin.
    openvdb::Coord lo = xform->worldToIndexCellCentered(openvdb::Vec3d(box.min.x() - pad, box.min.y() - pad, box.min.z() - pad));
    openvdb::Coord hi = xform->worldToIndexCellCentered(openvdb::Vec3d(box.max.x() + pad, box.max.y() + pad, box.max.z() + pad));
    for (int k = 0; k < 3; ++k) grid.dims_[k] = hi[k] - lo[k] + 1;
    grid.origin_ = Eigen::Vector3d(lo.x(), lo.y(), lo.z()) * voxel;
    grid.data_.resize(static_cast<size_t>(grid.dims_[0]) * grid.dims_[1] * grid.dims_[2]);
    auto accessor = vdb->getConstAccessor();
    float background = vdb->background();
    size_t n = 0;
    for (int z = 0; z < grid.dims_[2]; ++z)
      for (int y = 0; y < grid.dims_[1]; ++y)
        for (int x = 0; x < grid.dims_[0]; ++x) {
          float v;
          // Active voxels hold true distances (in mm: OpenVDB SDFs are in world units), however
          // deep. Inactive ones read +/- background: the sign is right, the magnitude a bound.
          if (!accessor.probeValue(openvdb::Coord(lo.x() + x, lo.y() + y, lo.z() + z), v))
            v = v < 0 ? -background : background;
          grid.data_[n++] = v;
        }
  } catch (const std::exception& e) {
    return MakeError(std::string("OpenVDB failed to build the distance field: ") + e.what());
  }
  return grid;
}

}  // namespace cogform
