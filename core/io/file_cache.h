// The folder cogform keeps what is costly to build and the same every time (a shape's distance
// field, its shell for the export), filed by content so a changed input never finds a stale entry.
// Entries are written whole under a temporary name and renamed into place, so that runs side by
// side share it safely; it is kept below a size by dropping the entries used longest ago.
#pragma once

#include <cstdint>
#include <string>

#include "geometry/sdf_grid.h"

namespace cogform {

// $XDG_CACHE_HOME/cogform, else ~/.cache/cogform; "" when neither is set (no cache).
std::string DefaultCacheDir();

constexpr uintmax_t kCacheBytes = uintmax_t{2} << 30;  // 2 GiB

// Marks an entry as just used, so that TrimCache keeps it longer.
void MarkCacheEntryUsed(const std::string& path);

// Removes the files of dir read or written longest ago until the rest fit in max_bytes.
void TrimCache(const std::string& dir, uintmax_t max_bytes = kCacheBytes);

// Distance fields in files dir/<key>.bin. A file that cannot be read or is not a field is taken as
// absent (and built again); one that cannot be written only makes the next run slower.
class FileSdfStore : public SdfGridStore {
 public:
  explicit FileSdfStore(std::string dir) : dir_(std::move(dir)) {}
  std::optional<SdfGrid> Find(const std::string& key) const override;
  void Keep(const std::string& key, const SdfGrid& grid) const override;
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
};

}  // namespace cogform
