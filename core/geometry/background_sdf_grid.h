// A distance field built on a thread of its own, so that a shape edit can show a valid state at
// once (on a warped field, SdfGrid::Warped) while the edited mesh's exact field is made.
#pragma once

#include <atomic>
#include <memory>
#include <optional>
#include <thread>

#include "geometry/sdf_grid.h"

namespace cogform {

class BackgroundSdfGrid {
 public:
  // Starts SdfGrid::Build(mesh, options) on a new thread (options.cancel is its own).
  BackgroundSdfGrid(Mesh mesh, SdfGridOptions options);
  // Cancels the build and waits for its thread (OpenVDB stops between its stages).
  ~BackgroundSdfGrid();
  BackgroundSdfGrid(const BackgroundSdfGrid&) = delete;
  BackgroundSdfGrid& operator=(const BackgroundSdfGrid&) = delete;

  bool ready() const { return done_.load(); }
  // Asks the build to stop; ready() soon after, and Take() then answers kCancelledBuild.
  void Cancel() { cancel_->store(true); }
  // The field, waiting for it when it is not ready yet; call once.
  Result<SdfGrid> Take();

 private:
  std::shared_ptr<std::atomic<bool>> cancel_ = std::make_shared<std::atomic<bool>>(false);
  std::atomic<bool> done_{false};
  std::optional<Result<SdfGrid>> result_;
  std::thread thread_;
};

}  // namespace cogform
