#include "fabrication/shell.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <mutex>

#include "io/json_util.h"

namespace cogform {
namespace {

struct CachedShell {
  std::string key;
  std::shared_ptr<FabGrid> shape, shell;
};

std::mutex& CacheMutex() {
  static std::mutex m;
  return m;
}
CachedShell& MemoryCache() {
  static CachedShell c;
  return c;
}

void Hash(uint64_t* h, const void* data, size_t n) {
  const unsigned char* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) *h = (*h ^ p[i]) * 1099511628211ull;
}

}  // namespace

std::string ShellCacheKey(const Mesh& mesh, double voxel_mm, double d_O, bool solid) {
  uint64_t h = 1469598103934665603ull;
  for (const auto& v : mesh.vertices) Hash(&h, v.data(), 3 * sizeof(double));
  for (const auto& t : mesh.triangles) Hash(&h, t.data(), 3 * sizeof(int));
  double params[3] = {voxel_mm, solid ? -1.0 : d_O, 1.0};  // the last: the cache's format
  Hash(&h, params, sizeof params);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

Result<ShellGrids> BuildShell(const Mesh& mesh, double voxel_mm, double d_O, bool solid, const std::string& cache_dir,
                              const Progress& progress) {
  std::string key = ShellCacheKey(mesh, voxel_mm, d_O, solid);
  {
    std::lock_guard<std::mutex> lock(CacheMutex());
    CachedShell& c = MemoryCache();
    if (c.key == key && c.shape && c.shell) return ShellGrids{c.shape->Copy(), c.shell->Copy(), true};
  }
  std::string path = cache_dir.empty() ? "" : cache_dir + "/shell-" + key + ".vdb";
  ShellGrids out;
  bool loaded = false;
  if (!path.empty() && std::filesystem::exists(path)) {
    auto grids = FabGrid::ReadVdb(path);
    if (grids && grids->size() == 2 && (*grids)[0].first == "shape" && (*grids)[1].first == "shell") {
      out.shape = std::move((*grids)[0].second);
      out.shell = std::move((*grids)[1].second);
      out.from_cache = loaded = true;
    }
  }
  if (!loaded) {
    double interior = solid ? FabGrid::kHalfWidthVoxels * voxel_mm : d_O + 4 * voxel_mm;
    auto shape = FabGrid::FromMesh(mesh, voxel_mm, interior, progress, "shape distance grid");
    if (!shape) return shape.error();
    out.shape = std::move(*shape);
    out.shell = out.shape.Copy();
    if (!solid) out.shell.MakeShell(d_O);
    out.shell.Normalize();
    if (!progress.Update("shell", 1)) return Progress::CancelledError();
    if (!path.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(cache_dir, ec);
      std::string tmp = TempSiblingPath(path);
      // A cache that cannot be written is only slower next time.
      bool written = !ec && FabGrid::WriteVdb(tmp, {{"shape", &out.shape}, {"shell", &out.shell}}, {}, {{"key", key}});
      if (written) std::filesystem::rename(tmp, path, ec);
      if (!written || ec) std::filesystem::remove(tmp, ec);
    }
  }
  std::lock_guard<std::mutex> lock(CacheMutex());
  CachedShell& c = MemoryCache();
  c.key = key;
  c.shape = std::make_shared<FabGrid>(out.shape.Copy());
  c.shell = std::make_shared<FabGrid>(out.shell.Copy());
  return out;
}

}  // namespace cogform
