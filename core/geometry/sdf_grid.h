// The target shape's signed distance field (mm, negative inside), built with OpenVDB and kept as
// a dense array for fast, thread-safe trilinear sampling inside Ceres cost functions. Unlike a
// plain narrow band, the interior holds true distances all the way to the medial axis.
#pragma once

#include <array>
#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geometry/axis_map.h"
#include "geometry/mesh.h"
#include "util/result.h"
#include "util/scalar.h"

namespace cogform {

class SdfGridStore;

struct SdfGridOptions {
  double voxel_size_mm = 0;         // 0: chosen by DefaultVoxelSize (max_voxels_per_side, min_voxels_across)
  int max_voxels_per_side = 256;
  double exterior_margin_mm = 12;   // true distances are kept this far outside (at most 32 voxels)
  // Where fields built before are kept (io/file_cache.h keeps them in files); none: always built.
  std::shared_ptr<const SdfGridStore> store;
  // Set to stop a build under way (it then fails with kCancelledBuild); not part of the field.
  std::shared_ptr<const std::atomic<bool>> cancel;
  // A long, thin shape (a train of 1000 gears, a sword) would be a voxel or two thick at
  // max_voxels_per_side along its length: its thinnest side gets at least this many, as long as
  // the grid holds no more voxels than a cube of max_voxels_per_side a side.
  // (Last, so that the brace-initialised options above keep their order.)
  int min_voxels_across = 32;
};

// The voxel a field of a shape with this bounding box is built at when options.voxel_size_mm is
// 0: the longest side over max_voxels_per_side, made finer until the thinnest side is
// min_voxels_across voxels, but never so fine that the box holds more than max_voxels_per_side^3
// voxels. 0 for a flat or empty box.
double DefaultVoxelSize(const Box3& box, const SdfGridOptions& options);

// The message of a build stopped through SdfGridOptions::cancel.
extern const char* const kCancelledBuild;

class SdfGrid {
 public:
  // The mesh must be closed (see CheckMesh); an open mesh is refused with an error.
  // With a store, a field built before for the same mesh and options is taken from it (the same
  // values), and one built here is handed to it.
  static Result<SdfGrid> Build(const Mesh& mesh, const SdfGridOptions& options = {});

  // What the store files a field by: the mesh's bytes and the options that shape the field.
  static std::string StoreKey(const Mesh& mesh, const SdfGridOptions& options);
  // The field as bytes and back; FromBytes refuses anything ToBytes did not write.
  std::string ToBytes() const;
  static Result<SdfGrid> FromBytes(const std::string& bytes);

  // The field of a shape edited by `maps` (one increasing map per axis, geometry/axis_map.h),
  // read through this one at once, sharing its values: at p it is s * (this field at the inverse
  // of the maps at p), s the least slope of any map. Each map stretches lengths by at least s, so
  // a point's distance to the edited surface is at least s times its preimage's distance to this
  // one: the warped field has the true field's sign and at most its magnitude, which is the safe
  // side both for parts kept inside (more room is never claimed) and for parts kept outside.
  // It equals the rebuilt field when every slope is the same (a uniform scale); otherwise it is
  // a bound until the edited mesh's own field is built. This field must be a built one (not
  // itself warped): an edit is always read from the shape as loaded.
  SdfGrid Warped(const std::array<AxisMap, 3>& maps) const;
  bool is_warped() const { return warp_ != nullptr; }
  // True when Warped(maps) is the edited shape's field itself: every slope is the same.
  static bool WarpIsExact(const std::array<AxisMap, 3>& maps);

  double voxel_size() const { return voxel_; }
  const Eigen::Vector3d& origin() const { return origin_; }
  const int* dims() const { return dims_; }
  // Where an exact search for the nearest surface at p may start: the field's magnitude and two
  // voxels, through a warp's largest stretch. An upper bound of the distance inside and within
  // the band kept outside; beyond it the field only holds a lower bound (the search then runs on).
  double DistanceBound(const double p[3]) const;

  // Trilinear interpolation of the distance at p (mm); on Jets the derivative is the exact
  // gradient of the interpolant. Outside the stored box the field is linearly extrapolated.
  template <typename T>
  T Distance(const T p[3]) const {
    if (!warp_) return Sampled(p);
    T q[3];
    for (int k = 0; k < 3; ++k) q[k] = warp_->inverse[k](p[k]);
    return T(warp_->least_slope) * Sampled(q);
  }

 private:
  struct Warp {
    std::array<AxisMap, 3> inverse;  // edited coordinates -> this field's
    double least_slope = 1, largest_slope = 1;
  };
  template <typename T>
  T Sampled(const T p[3]) const {
    T g[3];
    int i[3];
    for (int k = 0; k < 3; ++k) {
      g[k] = (p[k] - T(origin_[k])) / voxel_;
      double gs = ScalarOf(g[k]);
      int ik = static_cast<int>(std::floor(gs));
      i[k] = ik < 0 ? 0 : (ik > dims_[k] - 2 ? dims_[k] - 2 : ik);
    }
    T fx = g[0] - T(i[0]), fy = g[1] - T(i[1]), fz = g[2] - T(i[2]);
    auto v = [&](int a, int b, int c) {
      return static_cast<double>(data_[(static_cast<size_t>(i[2] + c) * dims_[1] + (i[1] + b)) * dims_[0] + (i[0] + a)]);
    };
    T c00 = v(0, 0, 0) * (T(1) - fx) + v(1, 0, 0) * fx;
    T c10 = v(0, 1, 0) * (T(1) - fx) + v(1, 1, 0) * fx;
    T c01 = v(0, 0, 1) * (T(1) - fx) + v(1, 0, 1) * fx;
    T c11 = v(0, 1, 1) * (T(1) - fx) + v(1, 1, 1) * fx;
    T c0 = c00 * (T(1) - fy) + c10 * fy;
    T c1 = c01 * (T(1) - fy) + c11 * fy;
    return c0 * (T(1) - fz) + c1 * fz;
  }

  double voxel_ = 1;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();  // world position of voxel (0,0,0)
  int dims_[3] = {0, 0, 0};
  // The values, shared by copies and warps (a field is never changed once built).
  std::shared_ptr<const std::vector<float>> values_;
  const float* data_ = nullptr;
  std::shared_ptr<const Warp> warp_;
};

// Keeps built distance fields between runs: Build asks it by key first and hands it what it built.
// Find returns nothing for a key it does not hold or cannot read (the field is then built again).
class SdfGridStore {
 public:
  virtual ~SdfGridStore() = default;
  virtual std::optional<SdfGrid> Find(const std::string& key) const = 0;
  virtual void Keep(const std::string& key, const SdfGrid& grid) const = 0;
};

}  // namespace cogform
