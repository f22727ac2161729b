// An edited shape's own queries, built on a thread of their own: its distance field and Embree's
// tree for fast exact queries. A shape edit shows a valid state at once (on a warped field,
// SdfGrid::Warped, and a tree built for speed) while these are made.
#pragma once

#include <atomic>
#include <memory>
#include <optional>
#include <thread>

#include "geometry/exact_shape.h"
#include "geometry/sdf_grid.h"

namespace cogform {

struct ShapeField {
  SdfGrid grid;
  std::unique_ptr<ExactShape> exact;  // ExactShape::Tree::kForQueries
};

class BackgroundShapeField {
 public:
  // Starts SdfGrid::Build(mesh, options), then ExactShape::Build(mesh), on a new thread
  // (options.cancel is its own).
  BackgroundShapeField(Mesh mesh, SdfGridOptions options);
  // Cancels the build and waits for its thread (OpenVDB stops between its stages).
  ~BackgroundShapeField();
  BackgroundShapeField(const BackgroundShapeField&) = delete;
  BackgroundShapeField& operator=(const BackgroundShapeField&) = delete;

  bool ready() const { return done_.load(); }
  // Asks the build to stop; ready() soon after, and Take() then answers kCancelledBuild.
  void Cancel() { cancel_->store(true); }
  // The field and tree, waiting for them when they are not ready yet; call once.
  Result<ShapeField> Take();

 private:
  std::shared_ptr<std::atomic<bool>> cancel_ = std::make_shared<std::atomic<bool>>(false);
  std::atomic<bool> done_{false};
  std::optional<Result<ShapeField>> result_;
  std::thread thread_;
};

}  // namespace cogform
