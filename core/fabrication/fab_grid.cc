#include "fabrication/fab_grid.h"

#include <openvdb/openvdb.h>
#include <openvdb/io/File.h>
#include <openvdb/tools/Composite.h>
#include <openvdb/tools/Interpolation.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/Prune.h>
#include <openvdb/tools/SignedFloodFill.h>
#include <openvdb/tools/VolumeToMesh.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <unordered_map>
#include <thread>
#include <unordered_set>

#include "fabrication/mesh_topology.h"
#include "geometry/mesh_check.h"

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

// Writes signed distances into the band of a level set as a union (min) of solids. Voxels deep
// inside one solid may sit in another's outer band, so blocks found wholly inside a solid are
// remembered and everything in them is inside at the end, before the flood fill sets the signs of
// the rest.
class BandWriter {
 public:
  // Blocks of 4^3 voxels, each inside one leaf of OpenVDB's tree (8^3): small enough that the
  // voxels evaluated around a surface are not many more than its band, large enough that a
  // block's centre rules out most of space at once.
  static constexpr int kBlock = 4;
  explicit BandWriter(double voxel) : grid_(NewLevelSet(voxel)), acc_(grid_->getAccessor()), h_(voxel) {
    bw_ = static_cast<float>(FabGrid::kHalfWidthVoxels * voxel);
  }

  template <typename Sdf>
  void Add(const Sdf& sdf, const Box3& world_box) {
    if (world_box.empty()) return;
    double pad = bw_ + h_;
    Coord lo(static_cast<int>(std::floor((world_box.min.x() - pad) / h_)), static_cast<int>(std::floor((world_box.min.y() - pad) / h_)),
             static_cast<int>(std::floor((world_box.min.z() - pad) / h_)));
    Coord hi(static_cast<int>(std::ceil((world_box.max.x() + pad) / h_)), static_cast<int>(std::ceil((world_box.max.y() + pad) / h_)),
             static_cast<int>(std::ceil((world_box.max.z() + pad) / h_)));
    auto floor_block = [](int v) { return static_cast<int>(std::floor(v / double(kBlock))) * kBlock; };
    double block_radius = std::sqrt(3.0) * 0.5 * (kBlock - 1) * h_;
    float values[kBlock * kBlock * kBlock];
    for (int bx = floor_block(lo.x()); bx <= hi.x(); bx += kBlock)
      for (int by = floor_block(lo.y()); by <= hi.y(); by += kBlock)
        for (int bz = floor_block(lo.z()); bz <= hi.z(); bz += kBlock) {
          Coord block(bx, by, bz);
          // Already wholly inside the union: nothing here can change.
          if (deep_.count(block)) continue;
          Eigen::Vector3d c((bx + 0.5 * (kBlock - 1)) * h_, (by + 0.5 * (kBlock - 1)) * h_, (bz + 0.5 * (kBlock - 1)) * h_);
          double f = sdf(c);
          if (f > block_radius + bw_) continue;
          if (f < -(block_radius + bw_)) {
            deep_.insert(block);
            continue;
          }
          bool any = false;
          int n = 0;
          for (int i = 0; i < kBlock; ++i)
            for (int j = 0; j < kBlock; ++j)
              for (int k = 0; k < kBlock; ++k, ++n) {
                double fv = sdf(Eigen::Vector3d((bx + i) * h_, (by + j) * h_, (bz + k) * h_));
                values[n] = static_cast<float>(std::max(fv, -static_cast<double>(bw_)));
                any = any || fv < bw_;
              }
          if (!any) continue;
          auto* leaf = acc_.touchLeaf(block);
          n = 0;
          for (int i = 0; i < kBlock; ++i)
            for (int j = 0; j < kBlock; ++j)
              for (int k = 0; k < kBlock; ++k, ++n) {
                if (values[n] >= bw_) continue;
                openvdb::Index off = FloatGrid::TreeType::LeafNodeType::coordToOffset(Coord(bx + i, by + j, bz + k));
                if (!leaf->isValueOn(off) || values[n] < leaf->getValue(off)) leaf->setValueOn(off, values[n]);
              }
        }
  }

  // Takes another writer's voxels and deep blocks (the per-thread writers of one grid).
  void Merge(BandWriter& other) {
    for (auto it = other.grid_->cbeginValueOn(); it; ++it) {
      float old;
      if (!acc_.probeValue(it.getCoord(), old) || *it < old) acc_.setValue(it.getCoord(), *it);
    }
    deep_.insert(other.deep_.begin(), other.deep_.end());
  }

  FloatGrid::Ptr Finish() {
    // Blocks wholly inside: every voxel of theirs in a leaf that exists is inside (the flood fill
    // below would take the sign of an inactive voxel from its leaf's scan lines, and a leaf only
    // partly written has none there).
    for (const Coord& block : deep_) {
      auto* leaf = acc_.probeLeaf(block);
      if (!leaf) continue;
      for (int i = 0; i < kBlock; ++i)
        for (int j = 0; j < kBlock; ++j)
          for (int k = 0; k < kBlock; ++k) {
            openvdb::Index off = FloatGrid::TreeType::LeafNodeType::coordToOffset(Coord(block.x() + i, block.y() + j, block.z() + k));
            leaf->setValueOnly(off, -bw_);
          }
    }
    for (auto it = grid_->beginValueOn(); it; ++it)
      if (std::abs(*it) >= bw_) it.setValueOff();
    openvdb::tools::signedFloodFill(grid_->tree());
    openvdb::tools::pruneLevelSet(grid_->tree());
    return grid_;
  }

 private:
  FloatGrid::Ptr grid_;
  FloatGrid::Accessor acc_;
  double h_;
  float bw_;
  std::unordered_set<Coord, CoordHash> deep_;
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
    FloatGrid::Ptr g = openvdb::tools::meshToSignedDistanceField<FloatGrid>(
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

// Writes count solids into one band, spread over the cores: each thread has its own writer and
// the writers are merged at the end. add(i, writer) writes solid i.
Result<FabGrid> WriteInParallel(size_t count, double voxel_mm, const Progress& progress, const std::string& stage,
                                const std::function<void(size_t, BandWriter&)>& add) {
  unsigned threads = std::max(1u, std::min(std::thread::hardware_concurrency(), 8u));
  threads = std::min<unsigned>(threads, std::max<size_t>(1, count));
  std::vector<std::unique_ptr<BandWriter>> writers;
  for (unsigned t = 0; t < threads; ++t) writers.push_back(std::make_unique<BandWriter>(voxel_mm));
  std::atomic<size_t> next{0}, done{0};
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      for (size_t i; (i = next++) < count;) {
        if (progress.cancelled()) return;
        add(i, *writers[t]);
        size_t n = ++done;
        if (n % 8 == 0) progress.Update(stage, double(n) / count);
      }
    });
  for (auto& th : pool) th.join();
  if (progress.cancelled()) return Progress::CancelledError();
  for (unsigned t = 1; t < threads; ++t) writers[0]->Merge(*writers[t]);
  return Wrap(writers[0]->Finish(), voxel_mm);
}

}  // namespace

Result<FabGrid> FabGrid::FromSolids(const std::vector<Solid>& solids, double voxel_mm, const Progress& progress,
                                    const std::string& stage) {
  return WriteInParallel(solids.size(), voxel_mm, progress, stage,
                         [&](size_t i, BandWriter& w) { w.Add(solids[i].distance, solids[i].box); });
}

Result<FabGrid> FabGrid::FromPrimitives(const std::vector<Primitive>& primitives, double voxel_mm,
                                        const Progress& progress, const std::string& stage) {
  return WriteInParallel(primitives.size(), voxel_mm, progress, stage, [&](size_t i, BandWriter& w) {
    const Primitive& p = primitives[i];
    Eigen::Isometry3d inverse = p.pose.inverse();
    w.Add([&](const Eigen::Vector3d& x) { return p.LocalDistance(inverse * x) - p.grow; }, p.Bounds());
  });
}

FabGrid FabGrid::FromFunction(const std::function<double(const Eigen::Vector3d&)>& sdf, const Box3& box,
                              double voxel_mm) {
  BandWriter w(voxel_mm);
  // Outside the box the solid is not: clip the function by the box so its band closes there.
  Eigen::Vector3d centre = box.center(), half = 0.5 * box.size();
  auto clipped = [&](const Eigen::Vector3d& x) {
    Eigen::Vector3d q = (x - centre).cwiseAbs() - half;
    double box_d = q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    return std::max(sdf(x), box_d);
  };
  w.Add(clipped, box);
  return Wrap(w.Finish(), voxel_mm);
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

}  // namespace

Result<Mesh> FabGrid::ToMesh(double adaptivity, const Progress& progress, const std::string& stage) const {
  if (progress.cancelled()) return Progress::CancelledError();
  try {
    Mesh m = Polygonize(*impl_->grid, adaptivity, nullptr);
    // Adaptive meshing can fold a face through another where features are thin: mesh those
    // places again without adaptivity (a few tries, growing the region), then everywhere.
    openvdb::BoolTree mask(false);
    double h = impl_->voxel;
    for (int attempt = 0; attempt < 3 && adaptivity > 0; ++attempt) {
      std::vector<Eigen::Vector3d> where;
      if (CountSelfIntersections(m, nullptr, &where) == 0) break;
      int reach = 4 << attempt;
      for (const auto& p : where) {
        Coord c(static_cast<int>(std::lround(p.x() / h)), static_cast<int>(std::lround(p.y() / h)),
                static_cast<int>(std::lround(p.z() / h)));
        mask.fill(openvdb::CoordBBox(c.offsetBy(-reach), c.offsetBy(reach)), true, true);
      }
      m = Polygonize(*impl_->grid, adaptivity, &mask);
      if (attempt == 2 && CountSelfIntersections(m, nullptr) > 0) m = Polygonize(*impl_->grid, 0, nullptr);
    }
    progress.Update(stage, 1);
    return m;
  } catch (const std::exception& e) {
    return MakeError(stage + ": OpenVDB could not mesh the grid (" + e.what() + ")");
  }
}

Status FabGrid::WriteVdb(const std::string& path, const std::vector<std::pair<std::string, const FabGrid*>>& grids,
                         const std::map<std::string, double>& metadata, const std::map<std::string, std::string>& text) {
  try {
    openvdb::initialize();
    openvdb::GridPtrVec out;
    for (const auto& [name, g] : grids) {
      FloatGrid::Ptr copy = g->impl().grid->deepCopy();
      copy->setName(name);
      copy->setGridClass(openvdb::GRID_LEVEL_SET);
      out.push_back(copy);
    }
    openvdb::MetaMap meta;
    for (const auto& [k, v] : metadata) meta.insertMeta(k, openvdb::DoubleMetadata(v));
    for (const auto& [k, v] : text) meta.insertMeta(k, openvdb::StringMetadata(v));
    openvdb::io::File file(path);
    file.setCompression(openvdb::io::COMPRESS_BLOSC | openvdb::io::COMPRESS_ACTIVE_MASK);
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
