#include "io/file_cache.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "io/json_util.h"

namespace cogform {

namespace fs = std::filesystem;

std::string DefaultCacheDir() {
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::string(x) + "/cogform";
  if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.cache/cogform";
  return "";
}

void MarkCacheEntryUsed(const std::string& path) {
  std::error_code ec;  // an entry that cannot be touched is only dropped sooner
  fs::last_write_time(path, fs::file_time_type::clock::now(), ec);
}

void TrimCache(const std::string& dir, uintmax_t max_bytes) {
  std::error_code ec;
  struct Entry {
    fs::path path;
    fs::file_time_type used;
    uintmax_t bytes;
  };
  std::vector<Entry> entries;
  uintmax_t total = 0;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    uintmax_t n = it->file_size(ec);
    if (ec) continue;
    entries.push_back({it->path(), it->last_write_time(ec), n});
    total += n;
  }
  if (total <= max_bytes) return;
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.used < b.used; });
  for (const auto& e : entries) {
    if (total <= max_bytes) break;
    if (fs::remove(e.path, ec)) total -= e.bytes;
  }
}

std::optional<SdfGrid> FileSdfStore::Find(const std::string& key) const {
  if (dir_.empty()) return std::nullopt;
  std::string path = (fs::path(dir_) / (key + ".bin")).string();
  auto bytes = ReadTextFile(path);
  if (!bytes) return std::nullopt;
  auto grid = SdfGrid::FromBytes(*bytes);
  if (!grid) return std::nullopt;
  MarkCacheEntryUsed(path);
  return std::move(*grid);
}

void FileSdfStore::Keep(const std::string& key, const SdfGrid& grid) const {
  if (dir_.empty()) return;
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) return;
  if (WriteFileAtomically((fs::path(dir_) / (key + ".bin")).string(), grid.ToBytes())) TrimCache(dir_);
}

}  // namespace cogform
