#include "geometry/background_shape_field.h"

namespace cogform {

namespace {

Result<ShapeField> BuildShapeField(const Mesh& mesh, const SdfGridOptions& options) {
  auto grid = SdfGrid::Build(mesh, options);
  if (!grid) return grid.error();
  if (options.cancel && options.cancel->load()) return MakeError(kCancelledBuild);
  auto exact = ExactShape::Build(mesh, ExactShape::Tree::kForQueries);
  if (!exact) return exact.error();
  return ShapeField{std::move(*grid), std::move(*exact)};
}

}  // namespace

BackgroundShapeField::BackgroundShapeField(Mesh mesh, SdfGridOptions options) {
  options.cancel = cancel_;
  thread_ = std::thread([this, mesh = std::move(mesh), options = std::move(options)] {
    result_.emplace(BuildShapeField(mesh, options));
    done_.store(true);
  });
}

BackgroundShapeField::~BackgroundShapeField() {
  Cancel();
  if (thread_.joinable()) thread_.join();
}

Result<ShapeField> BackgroundShapeField::Take() {
  if (thread_.joinable()) thread_.join();
  if (!result_) return MakeError("the distance field was taken before");
  Result<ShapeField> out = std::move(*result_);
  result_.reset();
  return out;
}

}  // namespace cogform
