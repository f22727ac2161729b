#include "fabrication/shell.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <mutex>

#include "io/file_cache.h"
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

}  // namespace

std::string ShellCacheKey(const Mesh& mesh, double voxel_mm, double d_O, bool solid) {
  Fingerprint f;
  AddToFingerprint(mesh, &f);
  double params[3] = {voxel_mm, solid ? -1.0 : d_O, 1.0};  // the last: the cache's format
  f.Add(params, sizeof params);
  return f.Hex();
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
      MarkCacheEntryUsed(path);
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
      else TrimCache(cache_dir);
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
