#include "geometry/sdf_grid.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/MeshToVolume.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <limits>
#include <tuple>
#include <utility>

#include "geometry/mesh_check.h"

namespace cogform {

namespace {

constexpr char kBytesMagic[8] = {'c', 'o', 'g', 's', 'd', 'f', '0', '1'};
constexpr size_t kHeaderBytes = sizeof kBytesMagic + 4 * sizeof(double) + 3 * sizeof(int32_t);

// OpenVDB asks this between the stages of a mesh-to-level-set; a true answer stops it.
class CancelFlag : public openvdb::util::NullInterrupter {
 public:
  explicit CancelFlag(const std::atomic<bool>* flag) : flag_(flag) {}
  bool wasInterrupted(int = -1) override { return flag_ && flag_->load(std::memory_order_relaxed); }

 private:
  const std::atomic<bool>* flag_;
};

}  // namespace

const char* const kCancelledBuild = "the distance field's build was cancelled";

namespace {

// The least and the largest slope of any of the maps.
std::pair<double, double> SlopeRange(const std::array<AxisMap, 3>& maps) {
  return {std::min({maps[0].min_slope(), maps[1].min_slope(), maps[2].min_slope()}),
          std::max({maps[0].max_slope(), maps[1].max_slope(), maps[2].max_slope()})};
}

}  // namespace

SdfGrid SdfGrid::Warped(const std::array<AxisMap, 3>& maps) const {
  assert(!warp_ && "a warp is read from a built field");
  SdfGrid g = *this;
  if (maps[0].is_identity() && maps[1].is_identity() && maps[2].is_identity()) return g;
  auto warp = std::make_shared<Warp>();
  std::tie(warp->least_slope, warp->largest_slope) = SlopeRange(maps);
  for (int k = 0; k < 3; ++k) warp->inverse[k] = maps[k].Inverse();
  g.warp_ = std::move(warp);
  return g;
}

bool SdfGrid::WarpIsExact(const std::array<AxisMap, 3>& maps) {
  const auto [least, largest] = SlopeRange(maps);
  return least == largest;
}

double SdfGrid::DistanceBound(const double p[3]) const {
  if (!warp_) return std::abs(Sampled(p)) + 2 * voxel_;
  double q[3];
  for (int k = 0; k < 3; ++k) q[k] = warp_->inverse[k](p[k]);
  return warp_->largest_slope * (std::abs(Sampled(q)) + 2 * voxel_);
}

std::string SdfGrid::StoreKey(const Mesh& mesh, const SdfGridOptions& options) {
  Fingerprint f;
  AddToFingerprint(mesh, &f);
  f.Add(options.voxel_size_mm);
  f.Add(static_cast<double>(options.max_voxels_per_side));
  f.Add(static_cast<double>(options.min_voxels_across));
  f.Add(options.exterior_margin_mm);
  f.Add(kBytesMagic, sizeof kBytesMagic);
  return "sdf-" + f.Hex();
}

std::string SdfGrid::ToBytes() const {
  // (Only built fields are stored: a warp is made again from its field in a moment.)
  const std::vector<float>& data = *values_;
  std::string out(kHeaderBytes + data.size() * sizeof(float), '\0');
  char* p = out.data();
  auto put = [&p](const void* v, size_t n) { std::memcpy(p, v, n), p += n; };
  put(kBytesMagic, sizeof kBytesMagic);
  double numbers[4] = {voxel_, origin_.x(), origin_.y(), origin_.z()};
  put(numbers, sizeof numbers);
  int32_t dims[3] = {dims_[0], dims_[1], dims_[2]};
  put(dims, sizeof dims);
  put(data.data(), data.size() * sizeof(float));
  return out;
}

Result<SdfGrid> SdfGrid::FromBytes(const std::string& bytes) {
  if (bytes.size() < kHeaderBytes || std::memcmp(bytes.data(), kBytesMagic, sizeof kBytesMagic) != 0)
    return MakeError("not a stored distance field");
  const char* p = bytes.data() + sizeof kBytesMagic;
  double numbers[4];
  std::memcpy(numbers, p, sizeof numbers), p += sizeof numbers;
  int32_t dims[3];
  std::memcpy(dims, p, sizeof dims), p += sizeof dims;
  SdfGrid g;
  if (!(numbers[0] > 0) || !std::isfinite(numbers[0])) return MakeError("a stored distance field with a bad voxel");
  size_t count = 1;
  for (int k = 0; k < 3; ++k) {
    if (dims[k] < 2 || dims[k] > (1 << 16)) return MakeError("a stored distance field with bad dimensions");
    g.dims_[k] = dims[k], count *= static_cast<size_t>(dims[k]);
  }
  if (bytes.size() != kHeaderBytes + count * sizeof(float)) return MakeError("a stored distance field of the wrong size");
  g.voxel_ = numbers[0];
  g.origin_ = Eigen::Vector3d(numbers[1], numbers[2], numbers[3]);
  auto values = std::make_shared<std::vector<float>>(count);
  std::memcpy(values->data(), p, count * sizeof(float));
  g.data_ = values->data();
  g.values_ = std::move(values);
  return g;
}

double DefaultVoxelSize(const Box3& box, const SdfGridOptions& options) {
  const Eigen::Vector3d size = box.size();
  if (!(size.minCoeff() > 0) || !size.allFinite()) return 0;
  const double per_side = std::max(8, options.max_voxels_per_side);
  const double along = size.maxCoeff() / per_side;
  const double across = size.minCoeff() / std::max(1, options.min_voxels_across);
  // The finest voxel the budget allows over the box itself (not its exterior margin, which is in
  // mm: a scaled shape gets the same voxels, scaled, and a uniform warp stays its own field).
  const double finest = std::cbrt(size.prod() / (per_side * per_side * per_side));
  return std::min(along, std::max(across, finest));
}

Result<SdfGrid> SdfGrid::Build(const Mesh& mesh, const SdfGridOptions& options) {
  MeshCheck check = CheckMesh(mesh);
  if (!check.is_closed())
    return MakeError("cannot build a distance field: " + check.Describe());
  std::string key;
  if (options.store) {
    key = StoreKey(mesh, options);
    if (auto kept = options.store->Find(key)) return std::move(*kept);
  }
  Box3 box = BoundingBox(mesh);
  double voxel = options.voxel_size_mm > 0 ? options.voxel_size_mm : DefaultVoxelSize(box, options);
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
    CancelFlag cancel(options.cancel.get());
    // Through the base class: the library's own instantiation is used (OpenVDB declares it extern),
    // so this file does not compile the mesh-to-volume templates again.
    auto vdb = openvdb::tools::meshToSignedDistanceField<openvdb::FloatGrid, openvdb::util::NullInterrupter>(
        cancel, *xform, points, triangles, quads, exterior, interior);
    if (cancel.wasInterrupted()) return MakeError(kCancelledBuild);

    // Dense copy over the bounding box grown by the exterior margin.
    openvdb::Coord lo = xform->worldToIndexCellCentered(openvdb::Vec3d(box.min.x() - pad, box.min.y() - pad, box.min.z() - pad));
    openvdb::Coord hi = xform->worldToIndexCellCentered(openvdb::Vec3d(box.max.x() + pad, box.max.y() + pad, box.max.z() + pad));
    for (int k = 0; k < 3; ++k) grid.dims_[k] = hi[k] - lo[k] + 1;
    grid.origin_ = Eigen::Vector3d(lo.x(), lo.y(), lo.z()) * voxel;
    auto values = std::make_shared<std::vector<float>>(static_cast<size_t>(grid.dims_[0]) * grid.dims_[1] * grid.dims_[2]);
    std::vector<float>& data = *values;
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
          data[n++] = v;
        }
    grid.data_ = data.data();
    grid.values_ = std::move(values);
  } catch (const std::exception& e) {
    return MakeError(std::string("OpenVDB failed to build the distance field: ") + e.what());
  }
  if (options.store) options.store->Keep(key, grid);
  return grid;
}

}  // namespace cogform
