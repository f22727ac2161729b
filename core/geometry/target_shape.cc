#include "geometry/target_shape.h"

#include <Eigen/Geometry>
#include <cmath>

#include "io/mesh_io.h"

namespace cogform {

namespace {

Status BuildShapeQueries(TargetShape* shape, const SdfGridOptions& options) {
  auto grid = SdfGrid::Build(shape->mesh, options);
  if (!grid) return MakeError(shape->source + ": " + grid.error().message);
  shape->grid = std::make_unique<SdfGrid>(std::move(*grid));
  auto exact = ExactShape::Build(shape->mesh);
  if (!exact) return MakeError(shape->source + ": " + exact.error().message);
  shape->exact = std::move(*exact);
  return Ok{};
}

}  // namespace

Result<char> ParseUpAxis(const std::string& text) {
  if (text == "x" || text == "y" || text == "z") return text[0];
  return MakeError("--shape-up takes x, y or z, not '" + text + "'");
}

Result<std::unique_ptr<TargetShape>> PrepareTargetShape(const Mesh& input, const std::string& source,
                                                        const ShapeOptions& options,
                                                        const Eigen::Vector2d& footprint) {
  auto shape = std::make_unique<TargetShape>();
  shape->source = source;
  shape->mesh = input;
  MeshCheck check = CheckMesh(shape->mesh);
  if (!check.is_closed()) return MakeError(source + ": " + check.Describe());
  shape->repairs = RepairMesh(&shape->mesh);
  shape->check = CheckMesh(shape->mesh);
  if (!shape->check.is_consistently_oriented()) return MakeError(source + ": " + shape->check.Describe());

  Eigen::Matrix3d up;
  if (options.up == 'y') up << 1, 0, 0, 0, 0, -1, 0, 1, 0;        // +Y -> +Z
  else if (options.up == 'x') up << 0, 0, -1, 0, 1, 0, 1, 0, 0;   // +X -> +Z
  else up.setIdentity();
  Mesh oriented = shape->mesh;
  TransformMesh(up, 1, Eigen::Vector3d::Zero(), &oriented);
  Box3 box = BoundingBox(oriented);
  double yaw = options.yaw_deg * M_PI / 180;
  if (std::isnan(options.yaw_deg)) {
    bool shape_long_x = box.size().x() >= box.size().y();
    bool mech_long_x = footprint.x() >= footprint.y();
    yaw = shape_long_x == mech_long_x ? 0 : M_PI / 2;
  }
  Eigen::Matrix3d rotation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * up;
  Mesh rotated = shape->mesh;
  TransformMesh(rotation, 1, Eigen::Vector3d::Zero(), &rotated);
  box = BoundingBox(rotated);
  double scale = options.size_mm > 0 ? options.size_mm / box.size().maxCoeff() : 1;
  Eigen::Vector3d translation(-box.center().x() * scale, -box.center().y() * scale, -box.min.z() * scale);
  TransformMesh(Eigen::Matrix3d::Identity(), scale, translation, &rotated);
  shape->mesh = std::move(rotated);
  shape->rotation = rotation;
  shape->scale = scale;
  shape->translation = translation;

  auto queries = BuildShapeQueries(shape.get(), options.grid);
  if (!queries) return queries.error();
  return shape;
}

Result<std::unique_ptr<TargetShape>> ReshapeTarget(const TargetShape& placed, Mesh edited,
                                                   const SdfGridOptions& grid_options) {
  auto shape = std::make_unique<TargetShape>();
  shape->source = placed.source;
  shape->repairs = placed.repairs;
  shape->rotation = placed.rotation;
  shape->scale = placed.scale;
  shape->translation = placed.translation;
  shape->mesh = std::move(edited);
  shape->check = CheckMesh(shape->mesh);
  // An edited shape is not kept in the store: an editor's slider makes a new mesh every step,
  // each of which would write a field of megabytes that nothing reads again.
  SdfGridOptions options = grid_options;
  options.store = nullptr;
  auto queries = BuildShapeQueries(shape.get(), options);
  if (!queries) return queries.error();
  return shape;
}

Result<std::unique_ptr<TargetShape>> LoadTargetShape(const std::string& path, const ShapeOptions& options,
                                                     const Eigen::Vector2d& footprint) {
  auto mesh = ReadMesh(path);
  if (!mesh) return mesh.error();
  return PrepareTargetShape(*mesh, path, options, footprint);
}

}  // namespace cogform
