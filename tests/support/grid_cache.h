// One folder of the build where the tests' sessions keep the shapes' distance fields, as the
// CLI's --cache does for a user: ctest runs every test in a process of its own, and a dozen of
// them open the same gearbox, whose field takes seconds to build (tens under the sanitizers).
// The first to need one builds and files it; the others read it (FileSdfStore writes whole files
// under a temporary name, so processes side by side share it safely). The field read back is the
// one built, bit for bit; SdfGrid's own tests build theirs.
#pragma once

#include <memory>

#include "io/file_cache.h"
#include "session/session.h"

namespace cogform::testing {

inline std::shared_ptr<const SdfGridStore> SharedGridStore() {
  return std::make_shared<FileSdfStore>(COGFORM_TEST_GRID_CACHE);
}

inline SessionOptions WithSharedGridCache(SessionOptions o = {}) {
  o.shape.grid.store = SharedGridStore();
  return o;
}

}  // namespace cogform::testing
