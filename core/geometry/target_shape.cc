#include "geometry/target_shape.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "util/text_format.h"

namespace cogform {

double ExactSignedDistance(const TargetShape& shape, const Eigen::Vector3d& p) {
  double within = std::numeric_limits<double>::infinity();
  if (shape.grid) within = shape.grid->DistanceBound(p.data());
  return shape.exact->SignedDistance(p, within);
}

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

namespace {

// The file's axis `up` turned to cogform's +Z.
Eigen::Matrix3d UpRotation(char up) {
  Eigen::Matrix3d r;
  if (up == 'y') r << 1, 0, 0, 0, 0, -1, 0, 1, 0;        // +Y -> +Z
  else if (up == 'x') r << 0, 0, -1, 0, 1, 0, 1, 0, 0;   // +X -> +Z
  else r.setIdentity();
  return r;
}

// How large the mechanism's box may grow inside the shape's box with `up` up: the least ratio of
// the shape's side to the mechanism's, long side of the footprint against long side.
double RoomWithUp(const Eigen::Vector3d& file_box, char up, const Eigen::Vector3d& extent) {
  // UpRotation only permutes and flips axes, so the turned box is the file's box with its sides permuted.
  Eigen::Vector3d box = (UpRotation(up).cwiseAbs() * file_box).eval();
  double shape_long = std::max(box.x(), box.y()), shape_short = std::min(box.x(), box.y());
  double mech_long = std::max({extent.x(), extent.y(), 1e-9}), mech_short = std::max(std::min(extent.x(), extent.y()), 1e-9);
  return std::min({box.z() / std::max(extent.z(), 1e-9), shape_long / mech_long, shape_short / mech_short});
}

}  // namespace

Result<std::unique_ptr<TargetShape>> PrepareTargetShape(const Mesh& input, const std::string& source,
                                                        const ShapeOptions& options,
                                                        const Eigen::Vector3d& extent) {
  auto shape = std::make_unique<TargetShape>();
  shape->source = source;
  shape->mesh = input;
  MeshCheck check = CheckMesh(shape->mesh);
  if (!check.is_closed()) return MakeError(source + ": " + check.Describe());
  shape->repairs = RepairMesh(&shape->mesh);
  shape->check = CheckMesh(shape->mesh);
  if (!shape->check.is_consistently_oriented()) return MakeError(source + ": " + shape->check.Describe());

  shape->up = options.up;
  if (options.up == 'a') {
    double best = -1;
    std::string tried;
    // (The sizes scale alike whichever axis is up: the figures are given at the final size.)
    const Eigen::Vector3d file_box = BoundingBox(shape->mesh).size();
    double to_mm = options.size_mm > 0 ? options.size_mm / file_box.maxCoeff() : 1;
    std::vector<std::pair<double, char>> rooms;
    for (char axis : {'z', 'y', 'x'}) {
      double room = RoomWithUp(file_box, axis, extent);
      tried += std::string(tried.empty() ? "" : ", ") + axis + " " + Printf("%.2f", room * to_mm);
      if (room > best * (1 + 1e-6)) best = room, shape->up = axis;
      rooms.push_back({room, axis});
    }
    shape->up_ranking = {shape->up};
    std::stable_sort(rooms.begin(), rooms.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    for (const auto& [room, axis] : rooms)
      if (axis != shape->up) shape->up_ranking.push_back(axis);
    shape->up_why = std::string("the file's ") + shape->up + " axis is put up: with it the mechanism's box can grow the most inside " +
                    "the shape's (times its own size, per axis up: " + tried + ")";
  }
  Eigen::Matrix3d up = UpRotation(shape->up);
  const Eigen::Vector2d footprint = extent.head<2>();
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

Result<std::unique_ptr<TargetShape>> WarpTarget(const TargetShape& placed, Mesh edited, const SdfGrid& loaded_grid,
                                               const std::array<AxisMap, 3>& maps) {
  auto shape = std::make_unique<TargetShape>();
  shape->source = placed.source;
  shape->repairs = placed.repairs;
  shape->rotation = placed.rotation;
  shape->up = placed.up, shape->up_why = placed.up_why, shape->up_ranking = placed.up_ranking;
  shape->scale = placed.scale;
  shape->translation = placed.translation;
  shape->mesh = std::move(edited);
  // Increasing maps move no vertex past another along any axis: the edges, their sides and the
  // faces' orientation are the placed mesh's, only the volume changes.
  shape->check = placed.check;
  shape->check.signed_volume = SignedVolume(shape->mesh);
  shape->grid = std::make_unique<SdfGrid>(loaded_grid.Warped(maps));
  auto exact = ExactShape::Build(shape->mesh, ExactShape::Tree::kForBuildSpeed);
  if (!exact) return MakeError(shape->source + ": " + exact.error().message);
  shape->exact = std::move(*exact);
  return shape;
}

}  // namespace cogform
