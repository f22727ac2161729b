#include "geometry/background_sdf_grid.h"

namespace cogform {

BackgroundSdfGrid::BackgroundSdfGrid(Mesh mesh, SdfGridOptions options) {
  options.cancel = cancel_;
  thread_ = std::thread([this, mesh = std::move(mesh), options = std::move(options)] {
    result_.emplace(SdfGrid::Build(mesh, options));
    done_.store(true);
  });
}

BackgroundSdfGrid::~BackgroundSdfGrid() {
  Cancel();
  if (thread_.joinable()) thread_.join();
}

Result<SdfGrid> BackgroundSdfGrid::Take() {
  if (thread_.joinable()) thread_.join();
  if (!result_) return MakeError("the distance field was taken before");
  Result<SdfGrid> out = std::move(*result_);
  result_.reset();
  return out;
}

}  // namespace cogform
