// A narrow-band level set (mm, negative inside) of the fabrication pipeline: the one opaque
// wrapper around OpenVDB's FloatGrid, so no openvdb type leaves core/fabrication/ (DESIGN.md 2).
// Every grid of one export shares its voxel size; CSG takes a second grid of the same size and
// consumes it (OpenVDB's csg* empty their second tree).
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "fabrication/polygon2d.h"
#include "fabrication/primitive.h"
#include "fabrication/progress.h"
#include "geometry/mesh.h"
#include "util/result.h"

namespace cogform {

class FabGrid {
 public:
  static constexpr int kHalfWidthVoxels = 3;  // the band each side of the surface

  FabGrid();
  ~FabGrid();
  FabGrid(FabGrid&&) noexcept;
  FabGrid& operator=(FabGrid&&) noexcept;
  FabGrid Copy() const;

  // A closed mesh (mm) as a level set; the band holds exact distances to its triangles, interior_mm
  // deep inside (at least the usual band). The mesh must be closed: an open one is refused.
  static Result<FabGrid> FromMesh(const Mesh& mesh, double voxel_mm, double interior_mm, const Progress& progress,
                                  const std::string& stage);
  // The union of primitives (exact distances in the band), evaluated in parallel.
  static Result<FabGrid> FromPrimitives(const std::vector<Primitive>& primitives, double voxel_mm,
                                        const Progress& progress, const std::string& stage);
  // The union of solids given by 1-Lipschitz signed distances, each inside its box.
  struct Solid {
    std::function<double(const Eigen::Vector3d&)> distance;
    Box3 box;
  };
  static Result<FabGrid> FromSolids(const std::vector<Solid>& solids, double voxel_mm, const Progress& progress,
                                    const std::string& stage);
  // A prism: the simple polygon outline (in the frame's x-y plane) between z0 and z1 of the frame,
  // whose z axis must lie along a grid axis (PrismAlongGridAxis). Every slice across that axis cuts the
  // voxels' centres at the same points, so the outline's 2D distances are found once and each
  // voxel's is closed-form from them and its height: the exact distance, without voxelising the
  // prism's triangles (a gear at 0.1 mm voxels several times faster).
  static Result<FabGrid> FromPrism(const Polygon2& outline, const Eigen::Isometry3d& frame, double z0, double z1,
                                   double voxel_mm);
  // Whether the prism's axis is a grid axis closely enough that taking it for one moves no point
  // of the prism by more than 1e-6 mm.
  static bool PrismAlongGridAxis(const Polygon2& outline, const Eigen::Isometry3d& frame, double z0, double z1);
  // Any 1-Lipschitz signed distance over a box (everything outside the box is outside).
  static FabGrid FromFunction(const std::function<double(const Eigen::Vector3d&)>& sdf, const Box3& box, double voxel_mm);
  static FabGrid Empty(double voxel_mm);

  bool empty() const;  // no voxel inside
  double voxel() const;
  size_t active_voxels() const;
  size_t memory_bytes() const;
  Box3 Bounds() const;  // world box of the active voxels

  // The shell of thickness t inside the surface: max(S, -(S + t)). The grid must hold exact
  // distances at least t + band deep (FromMesh with interior_mm >= t + 3 h).
  void MakeShell(double thickness_mm);
  void Union(FabGrid&& other);
  void Subtract(FabGrid&& other);
  void Intersect(FabGrid&& other);
  // Values beyond the band clamped and deactivated, tiles merged (what band arithmetic leaves).
  void Normalize();

  // Trilinear value at a world point (the band's width outside it); one per thread.
  class Sampler {
   public:
    explicit Sampler(const FabGrid& grid);
    ~Sampler();
    double operator()(const Eigen::Vector3d& world) const;

   private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
  };

  // The zero surface as an outward-oriented triangle mesh.
  // self_intersections, when given, gets the number of pairs of faces of the result that cross
  // (CountSelfIntersections), or -1 where the result was not counted.
  Result<Mesh> ToMesh(double adaptivity, const Progress& progress, const std::string& stage,
                      int* self_intersections = nullptr) const;

  // Named grids and numeric metadata into one .vdb file, inactive values left out. How the values
  // are kept: exactly (32-bit floats, blosc compressed: the cache, read back into an export), or
  // as 16-bit floats for looking at (a grid of the export: within 0.0005 mm of 0.75 mm, and
  // uncompressed, since blosc barely shrinks distances and doubles the writing time).
  enum class VdbValues { kExact, kHalf };
  static Status WriteVdb(const std::string& path, const std::vector<std::pair<std::string, const FabGrid*>>& grids,
                         const std::map<std::string, double>& metadata, const std::map<std::string, std::string>& text,
                         VdbValues values = VdbValues::kExact);
  // A .vdb this project wrote (the export's cache; never open files from elsewhere with OpenVDB 10);
  // metadata, when asked, gets the file's metadata as text.
  static Result<std::vector<std::pair<std::string, FabGrid>>> ReadVdb(const std::string& path,
                                                                     std::map<std::string, std::string>* metadata = nullptr);

  struct Impl;
  Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace cogform
