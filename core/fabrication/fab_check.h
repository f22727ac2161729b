// Checks of the exported meshes themselves, not of the intentions (FABRICATION.md 5.9): every
// part closed, manifold, oriented, one piece, free of self-intersections; no two parts closer than
// d_gap (meshing gears: not touching; parts pressed together by design: skipped), at the design
// pose and at every pose of a motion denser than the one the cutaways were swept at; the thinnest
// wall of every part with its place.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "fabrication/assembly.h"
#include "fabrication/mesh_topology.h"
#include "geometry/mesh_check.h"

namespace cogform {

struct PartReport {
  std::string name;
  int triangles = 0, vertices = 0;
  double volume_mm3 = 0, area_mm2 = 0;
  Box3 box;
  MeshCheck topology;
  int pieces = 0;
  int self_intersections = 0;
  Eigen::Vector3d self_intersection_at = Eigen::Vector3d::Zero();
  double thinnest_wall_mm = 0;
  Eigen::Vector3d thinnest_wall_at = Eigen::Vector3d::Zero();
  bool is_ok() const {
    return topology.is_valid_solid() && topology.degenerate_triangles == 0 && pieces == 1 && self_intersections == 0;
  }
};

struct PairReport {
  int a = -1, b = -1;           // parts
  std::string kind;             // "clearance", "meshing", "pressed"
  double required_mm = 0;       // what the worst distance must reach
  double worst_mm = 1e300;      // the smallest distance found (negative: overlapping); over a turn, a bound below it
  double worst_at_most_mm = std::numeric_limits<double>::quiet_NaN();  // over a turn: a bound above it
  static constexpr int kEveryAngle = -2;  // run: over every angle of a turn about one axis
  int run = -1, sample = -1;    // where (run -1: at the design pose; kEveryAngle: anywhere in the turn)
  Eigen::Vector3d at = Eigen::Vector3d::Zero();  // world point of the worst distance at that pose
  bool is_ok() const { return kind == "pressed" || worst_mm >= required_mm; }
};

struct FabChecks {
  std::vector<PartReport> parts;
  std::vector<PairReport> pairs;  // every pair that comes within reach, the worst of each
  double tolerance_mm = 0;        // allowed below d_gap: half the coarser voxel of the two parts at most
  size_t poses = 0;               // poses of the motion check
  std::vector<std::string> failures;  // plain words, one per failed check
  std::vector<std::string> thin_walls;
  bool is_ok() const { return failures.empty(); }
};

FabChecks CheckFabrication(const Fabrication& f, const FabOptions& options, const Progress& progress);

// Embree distance queries on one closed mesh, signed by angle-weighted pseudonormals
// (Baerentzen and Aanaes 2005): negative inside.
class MeshDistance {
 public:
  // corners: the mesh's SortedEdgeCorners when the caller has them (found here otherwise).
  explicit MeshDistance(const Mesh& mesh, const EdgeCorners* corners = nullptr);
  ~MeshDistance();
  MeshDistance(const MeshDistance&) = delete;
  MeshDistance& operator=(const MeshDistance&) = delete;
  // The signed distance when it is below limit in size, otherwise limit (mm).
  double Signed(const Eigen::Vector3d& p, double limit) const;
  // The first hit along a ray (mm), or a negative number when there is none.
  double Ray(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const;
  const Mesh& mesh() const;
  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace cogform
