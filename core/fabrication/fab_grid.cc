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
#include <thread>
#include <unordered_set>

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
  static constexpr int kBlock = 8;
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
    for (int bx = floor_block(lo.x()); bx <= hi.x(); bx += kBlock)
      for (int by = floor_block(lo.y()); by <= hi.y(); by += kBlock)
        for (int bz = floor_block(lo.z()); bz <= hi.z(); bz += kBlock) {
          Eigen::Vector3d c((bx + 0.5 * (kBlock - 1)) * h_, (by + 0.5 * (kBlock - 1)) * h_, (bz + 0.5 * (kBlock - 1)) * h_);
          double f = sdf(c);
          if (f > block_radius + bw_) continue;
          Coord block(bx, by, bz);
          if (f < -(block_radius + bw_)) {
            deep_.insert(block);
            continue;
          }
          for (int i = 0; i < kBlock; ++i)
            for (int j = 0; j < kBlock; ++j)
              for (int k = 0; k < kBlock; ++k) {
                Coord v(bx + i, by + j, bz + k);
                double fv = sdf(Eigen::Vector3d(v.x() * h_, v.y() * h_, v.z() * h_));
                if (fv >= bw_) continue;
                float value = static_cast<float>(std::max(fv, -static_cast<double>(bw_)));
                float old;
                if (!acc_.probeValue(v, old) || value < old) acc_.setValue(v, std::min(value, acc_.isValueOn(v) ? old : value));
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
    for (auto it = grid_->beginValueOn(); it; ++it) {
      const Coord& c = it.getCoord();
      Coord block(static_cast<int>(std::floor(c.x() / double(kBlock))) * kBlock,
                  static_cast<int>(std::floor(c.y() / double(kBlock))) * kBlock,
                  static_cast<int>(std::floor(c.z() / double(kBlock))) * kBlock);
      if (deep_.count(block)) it.setValue(-bw_);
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

Result<FabGrid> FabGrid::FromSolids(const std::vector<Solid>& solids, double voxel_mm, const Progress& progress,
                                    const std::string& stage) {
  unsigned threads = std::max(1u, std::min(std::thread::hardware_concurrency(), 8u));
  threads = std::min<unsigned>(threads, std::max<size_t>(1, solids.size()));
  std::vector<std::unique_ptr<BandWriter>> writers;
  for (unsigned t = 0; t < threads; ++t) writers.push_back(std::make_unique<BandWriter>(voxel_mm));
  std::atomic<size_t> next{0}, done{0};
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      for (size_t i; (i = next++) < solids.size();) {
        if (progress.cancelled()) return;
        writers[t]->Add(solids[i].distance, solids[i].box);
        size_t n = ++done;
        if (n % 8 == 0) progress.Update(stage, double(n) / solids.size());
      }
    });
  for (auto& th : pool) th.join();
  if (progress.cancelled()) return Progress::CancelledError();
  for (unsigned t = 1; t < threads; ++t) writers[0]->Merge(*writers[t]);
  return Wrap(writers[0]->Finish(), voxel_mm);
}

Result<FabGrid> FabGrid::FromPrimitives(const std::vector<Primitive>& primitives, double voxel_mm,
                                        const Progress& progress, const std::string& stage) {
  std::vector<Solid> solids;
  solids.reserve(primitives.size());
  for (const auto& p : primitives) {
    Eigen::Isometry3d inverse = p.pose.inverse();
    Primitive local = p;
    solids.push_back({[local, inverse](const Eigen::Vector3d& x) { return local.LocalDistance(inverse * x) - local.grow; },
                      p.Bounds()});
  }
  return FromSolids(solids, voxel_mm, progress, stage);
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

Result<Mesh> FabGrid::ToMesh(double adaptivity, const Progress& progress, const std::string& stage) const {
  if (progress.cancelled()) return Progress::CancelledError();
  std::vector<openvdb::Vec3s> points;
  std::vector<openvdb::Vec3I> triangles;
  std::vector<openvdb::Vec4I> quads;
  try {
    openvdb::tools::volumeToMesh(*impl_->grid, points, triangles, quads, 0.0, adaptivity, true);
  } catch (const std::exception& e) {
    return MakeError(stage + ": OpenVDB could not mesh the grid (" + e.what() + ")");
  }
  Mesh m;
  m.vertices.reserve(points.size());
  for (const auto& p : points) m.vertices.emplace_back(p.x(), p.y(), p.z());
  m.triangles.reserve(triangles.size() + 2 * quads.size());
  // OpenVDB winds its faces inwards: flip them. Quads split along their shorter diagonal.
  for (const auto& t : triangles) m.triangles.push_back({int(t[0]), int(t[2]), int(t[1])});
  for (const auto& q : quads) {
    double d02 = (m.vertices[q[0]] - m.vertices[q[2]]).squaredNorm();
    double d13 = (m.vertices[q[1]] - m.vertices[q[3]]).squaredNorm();
    if (d02 <= d13) {
      m.triangles.push_back({int(q[0]), int(q[2]), int(q[1])});
      m.triangles.push_back({int(q[0]), int(q[3]), int(q[2])});
    } else {
      m.triangles.push_back({int(q[0]), int(q[3]), int(q[1])});
      m.triangles.push_back({int(q[1]), int(q[3]), int(q[2])});
    }
  }
  progress.Update(stage, 1);
  return m;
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

Result<std::vector<std::pair<std::string, FabGrid>>> FabGrid::ReadVdb(const std::string& path) {
  std::vector<std::pair<std::string, FabGrid>> out;
  try {
    openvdb::initialize();
    openvdb::io::File file(path);
    file.open();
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
