#include "fabrication/fab_grid.h"

#include <openvdb/openvdb.h>
#include <openvdb/io/File.h>
#include <openvdb/tools/Composite.h>
#include <openvdb/tools/Interpolation.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/Morphology.h>
#include <openvdb/tools/Prune.h>
#include <openvdb/tools/SignedFloodFill.h>
#include <openvdb/tools/VolumeToMesh.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <unordered_map>
#include <thread>

#include "fabrication/mesh_topology.h"
#include "geometry/mesh_check.h"
#include "util/parallel_for.h"

// The mesher on float grids is compiled into libopenvdb already (its volumeToMesh, which OpenVDB
// instantiates for FloatGrid, runs it): using that one instead of compiling it here again takes
// two thirds of this file's build time away (187 s to 70 s of CPU under the sanitizers).
extern template void openvdb::tools::VolumeToMesh::operator()<openvdb::FloatGrid>(const openvdb::FloatGrid&);

namespace cogform {

using openvdb::Coord;
using openvdb::FloatGrid;

struct FabGrid::Impl {
  FloatGrid::Ptr grid;
  double voxel = 1;
  float background() const { return static_cast<float>(kHalfWidthVoxels * voxel); }
};

namespace {

// OpenVDB's interrupter on our Progress: reports percentages as they change, stops when cancelled.
class Interrupter : public openvdb::util::NullInterrupter {
 public:
  Interrupter(const Progress& progress, std::string stage) : progress_(progress), stage_(std::move(stage)) {}
  bool wasInterrupted(int percent = -1) override {
    if (percent >= 0 && percent != last_.exchange(percent)) return !progress_.Update(stage_, percent / 100.0);
    return progress_.cancelled();
  }

 private:
  const Progress& progress_;
  std::string stage_;
  std::atomic<int> last_{-1};
};

FloatGrid::Ptr NewLevelSet(double voxel) {
  openvdb::initialize();
  FloatGrid::Ptr g = FloatGrid::create(static_cast<float>(FabGrid::kHalfWidthVoxels * voxel));
  g->setTransform(openvdb::math::Transform::createLinearTransform(voxel));
  g->setGridClass(openvdb::GRID_LEVEL_SET);
  return g;
}

struct CoordHash {
  size_t operator()(const Coord& c) const {
    return (static_cast<size_t>(c.x()) * 73856093u) ^ (static_cast<size_t>(c.y()) * 19349663u) ^
           (static_cast<size_t>(c.z()) * 83492791u);
  }
};

// A solid for WriteUnion: a 1-Lipschitz signed distance and the box it is inside of.
struct UnionItem {
  std::function<double(const Eigen::Vector3d&)> sdf;
  Box3 box;
};

// The union (min) of many solids as a narrow-band level set. Space is cut into tiles of 16^3
// voxels (2^3 of OpenVDB's leaves) and tiles into blocks of 4^3. A tile looks only at the solids
// whose boxes reach it, a block only at those of them that can put one of its voxels in the band:
// a solid's distance at a centre bounds it over the tile or block around it, so most solids are
// ruled out at a tile's centre and most voxels deep inside the union (where the sweep of many
// overlapping poses is) are never evaluated. Tiles are disjoint, so each thread writes its own
// tree and the trees are merged node by node.
class UnionWriter {
 public:
  static constexpr int kTile = 16, kBlock = 4;

  UnionWriter(const std::vector<UnionItem>& items, double voxel)
      : items_(items), h_(voxel), bw_(static_cast<float>(FabGrid::kHalfWidthVoxels * voxel)) {
    double pad = bw_ + h_, side = kTile * h_;
    std::unordered_map<Coord, std::vector<uint32_t>, CoordHash> tiles;
    for (uint32_t i = 0; i < items_.size(); ++i) {
      const Box3& b = items_[i].box;
      if (b.empty()) continue;
      Coord lo = TileOf(b.min, -pad, side), hi = TileOf(b.max, pad, side);
      for (int x = lo.x(); x <= hi.x(); ++x)
        for (int y = lo.y(); y <= hi.y(); ++y)
          for (int z = lo.z(); z <= hi.z(); ++z) tiles[Coord(x, y, z)].push_back(i);
    }
    tiles_.reserve(tiles.size());
    for (auto& t : tiles) tiles_.push_back({t.first, std::move(t.second)});
  }

  Result<FloatGrid::Ptr> Write(const Progress& progress, const std::string& stage) {
    unsigned threads = std::max(1u, std::min(std::thread::hardware_concurrency(), 8u));
    threads = std::min<unsigned>(threads, std::max<size_t>(1, tiles_.size()));
    std::vector<FloatGrid::Ptr> grids(threads);
    std::atomic<size_t> next{0};
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads; ++t)
      pool.emplace_back([&, t] {
        grids[t] = NewLevelSet(h_);
        FloatGrid::Accessor acc = grids[t]->getAccessor();
        std::vector<std::pair<double, uint32_t>> near;
        std::vector<std::pair<double, uint32_t>> active;
        for (size_t i; (i = next++) < tiles_.size();) {
          if (progress.cancelled()) return;
          WriteTile(tiles_[i], &acc, &near, &active);
          if (i % 64 == 0) progress.Update(stage, double(i) / tiles_.size());
        }
      });
    for (auto& th : pool) th.join();
    if (progress.cancelled()) return Progress::CancelledError();
    for (unsigned t = 1; t < threads; ++t) grids[0]->tree().merge(grids[t]->tree(), openvdb::MERGE_NODES);
    FloatGrid::Ptr g = grids[0];
    // A leaf written only with values clamped deep inside has no band to take its sign from in
    // the flood fill below (it would take that of its first voxel, background): it is all inside,
    // since between deep inside and far outside there is always band.
    for (auto leaf = g->tree().beginLeaf(); leaf; ++leaf) {
      if (leaf->isEmpty()) continue;
      bool band = false;
      for (auto v = leaf->cbeginValueOn(); v && !band; ++v) band = std::abs(*v) < bw_;
      if (!band) leaf->fill(-bw_, false);
    }
    for (auto it = g->beginValueOn(); it; ++it)
      if (std::abs(*it) >= bw_) it.setValueOff();
    openvdb::tools::signedFloodFill(g->tree());
    openvdb::tools::pruneLevelSet(g->tree());
    return g;
  }

 private:
  struct Tile {
    Coord at;  // in tiles
    std::vector<uint32_t> items;
  };

  static Coord TileOf(const Eigen::Vector3d& p, double pad, double side) {
    return Coord(static_cast<int>(std::floor((p.x() + pad) / side)), static_cast<int>(std::floor((p.y() + pad) / side)),
                 static_cast<int>(std::floor((p.z() + pad) / side)));
  }
  Eigen::Vector3d Centre(const Coord& first_voxel, int n) const {
    return Eigen::Vector3d(first_voxel.x() + 0.5 * (n - 1), first_voxel.y() + 0.5 * (n - 1), first_voxel.z() + 0.5 * (n - 1)) * h_;
  }
  bool Reaches(const Box3& b, const Coord& first_voxel) const {
    double pad = bw_ + h_;
    for (int a = 0; a < 3; ++a) {
      double lo = first_voxel[a] * h_, hi = (first_voxel[a] + kBlock - 1) * h_;
      if (b.min[a] - pad > hi || b.max[a] + pad < lo) return false;
    }
    return true;
  }

  void WriteTile(const Tile& tile, FloatGrid::Accessor* acc, std::vector<std::pair<double, uint32_t>>* near,
                 std::vector<std::pair<double, uint32_t>>* active) const {
    const Coord base(tile.at.x() * kTile, tile.at.y() * kTile, tile.at.z() * kTile);
    const Eigen::Vector3d tc = Centre(base, kTile);
    const double tile_r = std::sqrt(3.0) * 0.5 * (kTile - 1) * h_, block_r = std::sqrt(3.0) * 0.5 * (kBlock - 1) * h_;
    near->clear();
    for (uint32_t i : tile.items) {
      double f = items_[i].sdf(tc);
      if (f < -(tile_r + bw_)) return;  // the whole tile is inside: nothing of the band is here
      if (f <= tile_r + bw_) near->push_back({f, i});
    }
    if (near->empty()) return;
    // The deepest first: a block inside one of them is found at once.
    std::sort(near->begin(), near->end());
    float values[kBlock * kBlock * kBlock];
    for (int bx = 0; bx < kTile; bx += kBlock)
      for (int by = 0; by < kTile; by += kBlock)
        for (int bz = 0; bz < kTile; bz += kBlock) {
          const Coord b0 = base.offsetBy(bx, by, bz);
          const Eigen::Vector3d bc = Centre(b0, kBlock);
          const double off_centre = (bc - tc).norm();
          active->clear();
          bool inside = false;
          for (const auto& [f_tile, i] : *near) {
            if (f_tile - off_centre > block_r + bw_) continue;  // cannot reach this block's band
            if (!Reaches(items_[i].box, b0)) continue;
            double f = items_[i].sdf(bc);
            if (f < -(block_r + bw_)) {
              inside = true;
              break;
            }
            if (f <= block_r + bw_) active->push_back({f, i});
          }
          if (inside || active->empty()) continue;
          // Nearest at the block's centre first: at a voxel, a solid whose centre distance less
          // the block's radius is no nearer than the least found so far cannot lower it, nor can
          // any after it (where many poses of a sweep overlap, most are never evaluated).
          std::sort(active->begin(), active->end());
          bool any = false;
          int n = 0;
          for (int i = 0; i < kBlock; ++i)
            for (int j = 0; j < kBlock; ++j)
              for (int k = 0; k < kBlock; ++k, ++n) {
                Eigen::Vector3d x((b0.x() + i) * h_, (b0.y() + j) * h_, (b0.z() + k) * h_);
                double v = bw_;
                for (const auto& [f_block, a] : *active) {
                  if (f_block - block_r >= v) break;
                  v = std::min(v, items_[a].sdf(x));
                  if (v <= -bw_) break;
                }
                // Decided on the stored float: a double just under the band's edge can round to it.
                values[n] = static_cast<float>(std::max(v, -static_cast<double>(bw_)));
                any = any || values[n] < bw_;
              }
          if (!any) continue;
          auto* leaf = acc->touchLeaf(b0);
          n = 0;
          for (int i = 0; i < kBlock; ++i)
            for (int j = 0; j < kBlock; ++j)
              for (int k = 0; k < kBlock; ++k, ++n)
                if (values[n] < bw_)
                  leaf->setValueOn(FloatGrid::TreeType::LeafNodeType::coordToOffset(b0.offsetBy(i, j, k)), values[n]);
        }
  }

  const std::vector<UnionItem>& items_;
  double h_;
  float bw_;
  std::vector<Tile> tiles_;
};

FabGrid Wrap(FloatGrid::Ptr grid, double voxel) {
  FabGrid g = FabGrid::Empty(voxel);
  g.impl().grid = std::move(grid);
  return g;
}

}  // namespace

FabGrid::FabGrid() : impl_(std::make_unique<Impl>()) {}
FabGrid::~FabGrid() = default;
FabGrid::FabGrid(FabGrid&&) noexcept = default;
FabGrid& FabGrid::operator=(FabGrid&&) noexcept = default;

FabGrid FabGrid::Empty(double voxel_mm) {
  FabGrid g;
  g.impl_->voxel = voxel_mm;
  g.impl_->grid = NewLevelSet(voxel_mm);
  return g;
}

FabGrid FabGrid::Copy() const {
  FabGrid g;
  g.impl_->voxel = impl_->voxel;
  g.impl_->grid = impl_->grid ? impl_->grid->deepCopy() : NewLevelSet(impl_->voxel);
  return g;
}

bool FabGrid::empty() const {
  if (!impl_->grid) return true;
  for (auto it = impl_->grid->cbeginValueAll(); it; ++it)
    if (*it < 0) return false;
  return true;
}
double FabGrid::voxel() const { return impl_->voxel; }
size_t FabGrid::active_voxels() const { return impl_->grid ? impl_->grid->activeVoxelCount() : 0; }
size_t FabGrid::memory_bytes() const { return impl_->grid ? impl_->grid->memUsage() : 0; }

Box3 FabGrid::Bounds() const {
  Box3 box;
  if (!impl_->grid || impl_->grid->activeVoxelCount() == 0) return box;
  openvdb::CoordBBox b = impl_->grid->evalActiveVoxelBoundingBox();
  double h = impl_->voxel;
  box.Extend(Eigen::Vector3d(b.min().x(), b.min().y(), b.min().z()) * h);
  box.Extend(Eigen::Vector3d(b.max().x(), b.max().y(), b.max().z()) * h);
  return box;
}

Result<FabGrid> FabGrid::FromMesh(const Mesh& mesh, double voxel_mm, double interior_mm, const Progress& progress,
                                  const std::string& stage) {
  MeshCheck check = CheckMesh(mesh);
  if (mesh.triangles.empty()) return MakeError(stage + ": the mesh is empty");
  if (!check.is_closed()) return MakeError(stage + ": " + check.Describe());
  openvdb::initialize();
  auto xform = openvdb::math::Transform::createLinearTransform(voxel_mm);
  std::vector<openvdb::Vec3s> points;
  points.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) points.emplace_back(v.x(), v.y(), v.z());
  std::vector<openvdb::Vec3I> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  std::vector<openvdb::Vec4I> quads;
  Interrupter interrupter(progress, stage);
  try {
    float in = static_cast<float>(std::max<double>(kHalfWidthVoxels, std::ceil(interior_mm / voxel_mm) + 1));
    // Through the base class: the library's own instantiation is used (OpenVDB declares it extern),
    // so this file does not compile the mesh-to-volume templates a second time.
    FloatGrid::Ptr g = openvdb::tools::meshToSignedDistanceField<FloatGrid, openvdb::util::NullInterrupter>(
        interrupter, *xform, points, triangles, quads, static_cast<float>(kHalfWidthVoxels), in);
    if (progress.cancelled()) return Progress::CancelledError();
    g->setGridClass(openvdb::GRID_LEVEL_SET);
    FabGrid out = Wrap(g, voxel_mm);
    return out;
  } catch (const std::exception& e) {
    return MakeError(stage + ": OpenVDB could not voxelise the mesh (" + e.what() + ")");
  }
}

namespace {

Result<FabGrid> WriteUnion(const std::vector<UnionItem>& items, double voxel_mm, const Progress& progress,
                           const std::string& stage) {
  auto g = UnionWriter(items, voxel_mm).Write(progress, stage);
  if (!g) return g.error();
  return Wrap(std::move(*g), voxel_mm);
}

}  // namespace

Result<FabGrid> FabGrid::FromSolids(const std::vector<Solid>& solids, double voxel_mm, const Progress& progress,
                                    const std::string& stage) {
  std::vector<UnionItem> items;
  items.reserve(solids.size());
  for (const auto& s : solids) items.push_back({s.distance, s.box});
  return WriteUnion(items, voxel_mm, progress, stage);
}

Result<FabGrid> FabGrid::FromPrimitives(const std::vector<Primitive>& primitives, double voxel_mm,
                                        const Progress& progress, const std::string& stage) {
  std::vector<UnionItem> items;
  items.reserve(primitives.size());
  for (const auto& p : primitives) {
    Eigen::Isometry3d inverse = p.pose.inverse();
    items.push_back({[p, inverse](const Eigen::Vector3d& x) { return p.LocalDistance(inverse * x) - p.grow; }, p.Bounds()});
  }
  return WriteUnion(items, voxel_mm, progress, stage);
}

bool FabGrid::PrismAlongGridAxis(const Polygon2& outline, const Eigen::Isometry3d& frame, double z0, double z1) {
  double reach = std::max(std::abs(z0), std::abs(z1));
  for (const auto& q : outline) reach = std::max(reach, q.norm());
  Eigen::Vector3d a = frame.linear().col(2).normalized();
  int k;
  a.cwiseAbs().maxCoeff(&k);
  double tilt = std::hypot(a[(k + 1) % 3], a[(k + 2) % 3]);  // its sine
  return std::isfinite(tilt) && tilt * reach <= 1e-6;
}

Result<FabGrid> FabGrid::FromPrism(const Polygon2& outline, const Eigen::Isometry3d& frame, double z0, double z1,
                                   double voxel_mm) {
  const Eigen::Matrix3d& R = frame.linear();
  const Eigen::Vector3d& t = frame.translation();
  if (outline.size() < 3 || !(z1 > z0)) return MakeError("a prism needs an outline of 3 points and a height");
  if (!PrismAlongGridAxis(outline, frame, z0, z1)) return MakeError("the prism's axis is not a grid axis");
  int a;
  R.col(2).cwiseAbs().maxCoeff(&a);
  const int u = (a + 1) % 3, v = (a + 2) % 3;
  const double h = voxel_mm, s = R(a, 2) > 0 ? 1 : -1;
  const float bw = static_cast<float>(kHalfWidthVoxels * voxel_mm);
  // The outline in the (u, v) plane, in voxels.
  Polygon2 lattice;
  lattice.reserve(outline.size());
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const auto& q : outline) {
    Eigen::Vector3d w = t + R.col(0) * q.x() + R.col(1) * q.y();
    lattice.emplace_back(w[u] / h, w[v] / h);
    lo = lo.cwiseMin(lattice.back()), hi = hi.cwiseMax(lattice.back());
  }
  const double band = kHalfWidthVoxels + 1;
  const int x0 = static_cast<int>(std::floor(lo.x() - band)), y0 = static_cast<int>(std::floor(lo.y() - band));
  const int nx = static_cast<int>(std::ceil(hi.x() + band)) - x0 + 1, ny = static_cast<int>(std::ceil(hi.y() + band)) - y0 + 1;
  std::vector<float> across = PolygonDistanceRaster(lattice, x0, y0, nx, ny, band);
  // Along the axis: the frame's z at index k is s (k h - t_a); the voxels from one band below the
  // lower face to one above the upper.
  const double w0 = t[a] + s * z0, w1 = t[a] + s * z1;
  const int k0 = static_cast<int>(std::floor((std::min(w0, w1) - bw) / h)) - 1;
  const int k1 = static_cast<int>(std::ceil((std::max(w0, w1) + bw) / h)) + 1;
  std::vector<double> along(k1 - k0 + 1);
  for (int k = k0; k <= k1; ++k) {
    double z = s * (k * h - t[a]);
    along[k - k0] = std::max(z0 - z, z - z1);  // signed distance to the slab between the faces
  }
  FloatGrid::Ptr g = NewLevelSet(h);
  FloatGrid::Accessor acc = g->getAccessor();
  Coord c;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double d2 = across[static_cast<size_t>(j) * nx + i] * h;
      if (d2 >= bw) continue;
      c[u] = x0 + i, c[v] = y0 + j;
      for (int k = k0; k <= k1; ++k) {
        const double dz = along[k - k0];
        const double d = (d2 > 0 || dz > 0) ? std::hypot(std::max(d2, 0.0), std::max(dz, 0.0)) : std::max(d2, dz);
        const float value = static_cast<float>(d);
        if (std::abs(value) >= bw) continue;
        c[a] = k;
        acc.setValue(c, value);
      }
    }
  openvdb::tools::signedFloodFill(g->tree());
  openvdb::tools::pruneLevelSet(g->tree());
  return Wrap(std::move(g), voxel_mm);
}

FabGrid FabGrid::FromFunction(const std::function<double(const Eigen::Vector3d&)>& sdf, const Box3& box,
                              double voxel_mm) {
  // Outside the box the solid is not: clip the function by the box so its band closes there.
  Eigen::Vector3d centre = box.center(), half = 0.5 * box.size();
  auto clipped = [sdf, centre, half](const Eigen::Vector3d& x) {
    Eigen::Vector3d q = (x - centre).cwiseAbs() - half;
    double box_d = q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    return std::max(sdf(x), box_d);
  };
  auto g = WriteUnion({{clipped, box}}, voxel_mm, Progress(), "");
  return g ? std::move(*g) : FabGrid::Empty(voxel_mm);
}

void FabGrid::MakeShell(double t) {
  FloatGrid::Ptr out = NewLevelSet(impl_->voxel);
  float bw = impl_->background();
  auto acc = out->getAccessor();
  for (auto it = impl_->grid->cbeginValueOn(); it; ++it) {
    float s = *it;
    float o = std::max(s, -(s + static_cast<float>(t)));
    if (std::abs(o) < bw) acc.setValue(it.getCoord(), o);
    else if (o < 0) acc.setValueOff(it.getCoord(), -bw);
  }
  // Everything the source left inactive lies outside the shell: the deep interior (S below
  // -(t + band)) and the far exterior. Inside voxels of a thick shell stay marked by their sign.
  openvdb::tools::pruneLevelSet(out->tree());
  impl_->grid = out;
}

void FabGrid::Union(FabGrid&& other) { openvdb::tools::csgUnion(*impl_->grid, *other.impl_->grid); }
void FabGrid::Subtract(FabGrid&& other) { openvdb::tools::csgDifference(*impl_->grid, *other.impl_->grid); }
void FabGrid::Intersect(FabGrid&& other) { openvdb::tools::csgIntersection(*impl_->grid, *other.impl_->grid); }

void FabGrid::Normalize() {
  float bw = impl_->background();
  for (auto it = impl_->grid->beginValueOn(); it; ++it)
    if (std::abs(*it) >= bw) {
      it.setValue(*it < 0 ? -bw : bw);
      it.setValueOff();
    }
  openvdb::tools::pruneLevelSet(impl_->grid->tree());
}

struct FabGrid::Sampler::Impl {
  FloatGrid::ConstAccessor acc;
  double inv_h;
  explicit Impl(const FloatGrid& g, double h) : acc(g.getConstAccessor()), inv_h(1.0 / h) {}
};

FabGrid::Sampler::Sampler(const FabGrid& grid)
    : impl_(std::make_unique<Impl>(*grid.impl().grid, grid.voxel())) {}
FabGrid::Sampler::~Sampler() = default;

double FabGrid::Sampler::operator()(const Eigen::Vector3d& world) const {
  openvdb::Vec3d index(world.x() * impl_->inv_h, world.y() * impl_->inv_h, world.z() * impl_->inv_h);
  return openvdb::tools::BoxSampler::sample(impl_->acc, index);
}

namespace {

// The zero surface as a triangle mesh: OpenVDB's mesher, with adaptivity switched off where the
// mask is active; vertices at one place welded, faces outward and of non-zero area.
Mesh Polygonize(const FloatGrid& grid, double adaptivity, const openvdb::BoolTree* mask) {
  openvdb::tools::VolumeToMesh mesher(0.0, adaptivity, true);
  if (mask) mesher.setAdaptivityMask(openvdb::BoolTree::ConstPtr(new openvdb::BoolTree(*mask)));
  mesher(grid);
  size_t np = mesher.pointListSize();
  const auto& pts = mesher.pointList();
  Mesh m;
  m.vertices.reserve(np);
  // Where the surface passes through voxel centres exactly, OpenVDB puts several vertices at one
  // place: they are welded, so that no face has zero area.
  std::vector<int> id(np);
  struct Key {
    float x, y, z;
    bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
  };
  struct KeyHash {
    size_t operator()(const Key& k) const {
      uint32_t a, b, c;
      std::memcpy(&a, &k.x, 4), std::memcpy(&b, &k.y, 4), std::memcpy(&c, &k.z, 4);
      return (size_t(a) * 73856093u) ^ (size_t(b) * 19349663u) ^ (size_t(c) * 83492791u);
    }
  };
  std::unordered_map<Key, int, KeyHash> seen;
  seen.reserve(np);
  for (size_t i = 0; i < np; ++i) {
    Key k{pts[i].x(), pts[i].y(), pts[i].z()};
    auto it = seen.emplace(k, static_cast<int>(m.vertices.size()));
    if (it.second) m.vertices.emplace_back(pts[i].x(), pts[i].y(), pts[i].z());
    id[i] = it.first->second;
  }
  // OpenVDB winds its faces inwards: flip them. Quads split along their shorter diagonal; a face
  // that repeats a welded vertex is dropped (its neighbours keep the mesh closed).
  auto add = [&](unsigned a0, unsigned b0, unsigned c0) {
    int a = id[a0], b = id[b0], c = id[c0];
    if (a != b && b != c && a != c) m.triangles.push_back({a, b, c});
  };
  auto& pools = mesher.polygonPoolList();
  for (size_t n = 0; n < mesher.polygonPoolListSize(); ++n) {
    const auto& pool = pools[n];
    for (size_t i = 0; i < pool.numTriangles(); ++i) {
      const auto& t = pool.triangle(i);
      add(t[0], t[2], t[1]);
    }
    for (size_t i = 0; i < pool.numQuads(); ++i) {
      const auto& q = pool.quad(i);
      double d02 = (m.vertices[id[q[0]]] - m.vertices[id[q[2]]]).squaredNorm();
      double d13 = (m.vertices[id[q[1]]] - m.vertices[id[q[3]]]).squaredNorm();
      if (d02 <= d13) {
        add(q[0], q[2], q[1]);
        add(q[0], q[3], q[2]);
      } else {
        add(q[0], q[3], q[1]);
        add(q[1], q[3], q[2]);
      }
    }
  }
  return m;
}

// Where adaptive meshing is likely to fold a face through another: voxels by the surface where the
// distance's gradient (central differences) is well below 1, which happens only where two sides of
// the surface face each other within a few voxels (a thin wall, a narrow slot, a crease), grown by
// one voxel. Found first, they spare a whole second meshing in the common case.
openvdb::BoolTree ThinOrCreasedVoxels(const FloatGrid& grid, double h) {
  std::vector<const openvdb::FloatTree::LeafNodeType*> leaves;
  grid.tree().getNodes(leaves);
  const size_t chunks = std::min<size_t>(64, leaves.size());
  std::vector<openvdb::BoolTree> found(chunks, openvdb::BoolTree(false));
  // By the surface: within 1.5 voxels. Low: a central difference (over 2 h) below half of 2 h.
  const float near = static_cast<float>(1.5 * h), low = static_cast<float>(0.5 * 2 * h);
  ParallelFor(chunks, [&](size_t c) {
    auto acc = grid.getConstAccessor();
    openvdb::tree::ValueAccessor<openvdb::BoolTree> out(found[c]);
    for (size_t l = c; l < leaves.size(); l += chunks)
      for (auto it = leaves[l]->cbeginValueOn(); it; ++it) {
        if (std::abs(*it) > near) continue;
        const Coord q = it.getCoord();
        float gx = acc.getValue(q.offsetBy(1, 0, 0)) - acc.getValue(q.offsetBy(-1, 0, 0));
        float gy = acc.getValue(q.offsetBy(0, 1, 0)) - acc.getValue(q.offsetBy(0, -1, 0));
        float gz = acc.getValue(q.offsetBy(0, 0, 1)) - acc.getValue(q.offsetBy(0, 0, -1));
        if (gx * gx + gy * gy + gz * gz < low * low) out.setValueOn(q, true);
      }
  });
  openvdb::BoolTree mask(false);
  for (auto& t : found) mask.topologyUnion(t);
  if (!mask.empty()) openvdb::tools::dilateActiveValues(mask, 1, openvdb::tools::NN_FACE_EDGE_VERTEX, openvdb::tools::IGNORE_TILES);
  return mask;
}

}  // namespace

Result<Mesh> FabGrid::ToMesh(double adaptivity, const Progress& progress, const std::string& stage,
                             int* self_intersections) const {
  if (progress.cancelled()) return Progress::CancelledError();
  if (self_intersections) *self_intersections = -1;
  try {
    // Adaptive meshing can fold a face through another where features are thin: no adaptivity
    // where that is foreseen, and where it happens all the same, those places meshed again
    // without it (a few tries, growing the region), then everywhere.
    double h = impl_->voxel;
    openvdb::BoolTree mask = adaptivity > 0 ? ThinOrCreasedVoxels(*impl_->grid, h) : openvdb::BoolTree(false);
    Mesh m = Polygonize(*impl_->grid, adaptivity, mask.empty() ? nullptr : &mask);
    for (int attempt = 0; attempt <= 3 && adaptivity > 0; ++attempt) {
      std::vector<Eigen::Vector3d> where;
      int count = CountSelfIntersections(m, nullptr, &where);
      if (count == 0) {
        if (self_intersections) *self_intersections = 0;
        break;
      }
      if (attempt == 3) {
        m = Polygonize(*impl_->grid, 0, nullptr);  // not counted: the checks will
        break;
      }
      int reach = 4 << attempt;
      for (const auto& p : where) {
        Coord c(static_cast<int>(std::lround(p.x() / h)), static_cast<int>(std::lround(p.y() / h)),
                static_cast<int>(std::lround(p.z() / h)));
        mask.fill(openvdb::CoordBBox(c.offsetBy(-reach), c.offsetBy(reach)), true, true);
      }
      m = Polygonize(*impl_->grid, adaptivity, &mask);
    }
    progress.Update(stage, 1);
    return m;
  } catch (const std::exception& e) {
    return MakeError(stage + ": OpenVDB could not mesh the grid (" + e.what() + ")");
  }
}

Status FabGrid::WriteVdb(const std::string& path, const std::vector<std::pair<std::string, const FabGrid*>>& grids,
                         const std::map<std::string, double>& metadata, const std::map<std::string, std::string>& text,
                         VdbValues values) {
  try {
    openvdb::initialize();
    openvdb::GridPtrVec out;
    for (const auto& [name, g] : grids) {
      // A copy that shares the tree: only the name and class are its own.
      FloatGrid::Ptr copy = g->impl().grid->copy();
      copy->setName(name);
      copy->setGridClass(openvdb::GRID_LEVEL_SET);
      copy->setSaveFloatAsHalf(values == VdbValues::kHalf);
      out.push_back(copy);
    }
    openvdb::MetaMap meta;
    for (const auto& [k, v] : metadata) meta.insertMeta(k, openvdb::DoubleMetadata(v));
    for (const auto& [k, v] : text) meta.insertMeta(k, openvdb::StringMetadata(v));
    openvdb::io::File file(path);
    file.setCompression(values == VdbValues::kHalf ? openvdb::io::COMPRESS_ACTIVE_MASK
                                                   : openvdb::io::COMPRESS_BLOSC | openvdb::io::COMPRESS_ACTIVE_MASK);
    file.write(out, meta);
    file.close();
  } catch (const std::exception& e) {
    return MakeError(path + ": cannot write the grids (" + e.what() + ")");
  }
  return Ok{};
}

Result<std::vector<std::pair<std::string, FabGrid>>> FabGrid::ReadVdb(const std::string& path,
                                                                     std::map<std::string, std::string>* metadata) {
  std::vector<std::pair<std::string, FabGrid>> out;
  try {
    openvdb::initialize();
    openvdb::io::File file(path);
    file.open();
    if (metadata) {
      openvdb::MetaMap::Ptr meta = file.getMetadata();
      for (auto it = meta->beginMeta(); it != meta->endMeta(); ++it) (*metadata)[it->first] = it->second->str();
    }
    for (auto it = file.beginName(); it != file.endName(); ++it) {
      auto base = file.readGrid(it.gridName());
      FloatGrid::Ptr g = openvdb::gridPtrCast<FloatGrid>(base);
      if (!g) return MakeError(path + ": grid '" + it.gridName() + "' is not a float grid");
      double h = g->voxelSize()[0];
      out.emplace_back(it.gridName(), Wrap(g, h));
    }
    file.close();
  } catch (const std::exception& e) {
    return MakeError(path + ": cannot read the grids (" + e.what() + ")");
  }
  return out;
}

}  // namespace cogform
