// Generates the project's own target shapes from signed-distance primitives (smooth unions of
// rounded boxes, cylinders cut as wheel wells) and meshes them with OpenVDB:
//   cogform-make-assets OUT_DIR      writes car.obj, pickup.obj and gearbox.obj (mm, +Z up)
#include <openvdb/openvdb.h>
#include <openvdb/tools/VolumeToMesh.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

#include "geometry/mesh_check.h"
#include "io/mesh_io.h"

using namespace cogform;
using Sdf = std::function<double(const Eigen::Vector3d&)>;

namespace {

double RoundedBox(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double r) {
  Eigen::Vector3d c = 0.5 * (lo + hi), h = 0.5 * (hi - lo) - Eigen::Vector3d::Constant(r);
  Eigen::Vector3d q = (p - c).cwiseAbs() - h;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0) - r;
}
// Cylinder along Y through (x, z), radius r, limited to |y| in [y0, y1].
double WheelWell(const Eigen::Vector3d& p, double x, double z, double r, double y0, double y1) {
  double radial = std::hypot(p.x() - x, p.z() - z) - r;
  double ay = std::abs(p.y());
  double slab = std::max(y0 - ay, ay - y1);
  return std::max(radial, slab);
}
double SmoothUnion(double a, double b, double k) {
  double h = std::clamp(0.5 + 0.5 * (b - a) / k, 0.0, 1.0);
  return b * (1 - h) + a * h - k * h * (1 - h);
}

int Write(const std::string& path, const Sdf& sdf, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double voxel) {
  auto grid = openvdb::FloatGrid::create(3 * voxel);
  grid->setTransform(openvdb::math::Transform::createLinearTransform(voxel));
  grid->setGridClass(openvdb::GRID_LEVEL_SET);
  auto acc = grid->getAccessor();
  openvdb::Coord a = grid->transform().worldToIndexCellCentered(openvdb::Vec3d(lo.x(), lo.y(), lo.z()));
  openvdb::Coord b = grid->transform().worldToIndexCellCentered(openvdb::Vec3d(hi.x(), hi.y(), hi.z()));
  for (int x = a.x(); x <= b.x(); ++x)
    for (int y = a.y(); y <= b.y(); ++y)
      for (int z = a.z(); z <= b.z(); ++z) {
        // Every voxel of the box is active: the composed SDF is only a distance bound near the
        // cuts, so a narrow band could miss sign changes there and leave cracks in the mesh.
        double d = std::clamp(sdf(Eigen::Vector3d(x, y, z) * voxel), -3 * voxel, 3 * voxel);
        acc.setValue(openvdb::Coord(x, y, z), static_cast<float>(d));
      }
  std::vector<openvdb::Vec3s> points;
  std::vector<openvdb::Vec3I> tris;
  std::vector<openvdb::Vec4I> quads;
  openvdb::tools::volumeToMesh(*grid, points, tris, quads, 0.0, 0.02);
  Mesh mesh;
  for (const auto& p : points) mesh.vertices.emplace_back(p.x(), p.y(), p.z());
  // OpenVDB orients faces inwards for a level set: flip to outward.
  for (const auto& t : tris) mesh.triangles.push_back({int(t[0]), int(t[2]), int(t[1])});
  for (const auto& q : quads) {
    mesh.triangles.push_back({int(q[0]), int(q[2]), int(q[1])});
    mesh.triangles.push_back({int(q[0]), int(q[3]), int(q[2])});
  }
  RepairMesh(&mesh);
  MeshCheck check = CheckMesh(mesh);
  if (!check.is_valid_solid()) {
    std::fprintf(stderr, "%s: generated mesh is not a valid solid: %s\n", path.c_str(), check.Describe().c_str());
    return 1;
  }
  auto s = WriteObj(mesh, path);
  if (!s) {
    std::fprintf(stderr, "%s\n", s.error().message.c_str());
    return 1;
  }
  std::printf("wrote %s: %zu triangles, volume %.0f mm^3\n", path.c_str(), mesh.triangles.size(), check.signed_volume);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: cogform-make-assets OUT_DIR\n");
    return 2;
  }
  openvdb::initialize();
  std::string dir = argv[1];
  // A coupe, 200 x 84 x 62 mm: body with 12 mm ground clearance, a cabin, four wheel wells with
  // tyres in them (like car models found online, the wheels are part of the closed mesh).
  Sdf car = [](const Eigen::Vector3d& p) {
    double body = RoundedBox(p, {-100, -42, 12}, {100, 42, 44}, 7);
    double cabin = RoundedBox(p, {-50, -36, 30}, {38, 36, 62}, 10);
    double d = SmoothUnion(body, cabin, 6);
    for (double x : {-62.0, 62.0}) d = std::max(d, -WheelWell(p, x, 21, 25, 30, 60));
    for (double x : {-62.0, 62.0}) d = std::min(d, WheelWell(p, x, 21, 21, 31, 41));  // tyres
    return d;
  };
  // A pickup truck, 200 x 86 x 90 mm: tall cab at the front (-X), open-top bed behind it.
  Sdf pickup = [](const Eigen::Vector3d& p) {
    double chassis = RoundedBox(p, {-100, -43, 14}, {100, 43, 50}, 6);
    double cab = RoundedBox(p, {-70, -40, 40}, {0, 40, 90}, 10);
    double bed_wall = RoundedBox(p, {0, -43, 40}, {100, 43, 62}, 4);
    double d = SmoothUnion(SmoothUnion(chassis, cab, 5), bed_wall, 3);
    d = std::max(d, -RoundedBox(p, {6, -37, 52}, {94, 37, 80}, 3));  // the bed is hollow
    for (double x : {-60.0, 64.0}) d = std::max(d, -WheelWell(p, x, 23, 27, 30, 60));
    for (double x : {-60.0, 64.0}) d = std::min(d, WheelWell(p, x, 23, 23, 31, 42));  // tyres
    return d;
  };
  // A closed box for the small gear-train template: 80 x 50 x 60 mm.
  Sdf gearbox = [](const Eigen::Vector3d& p) { return RoundedBox(p, {-40, -25, 0}, {40, 25, 60}, 5); };
  int failures = 0;
  failures += Write(dir + "/car.obj", car, {-106, -48, -6}, {106, 48, 68}, 1.0);
  failures += Write(dir + "/pickup.obj", pickup, {-106, -49, -6}, {106, 49, 96}, 1.0);
  failures += Write(dir + "/gearbox.obj", gearbox, {-46, -31, -6}, {46, 31, 66}, 1.0);
  return failures ? 1 : 0;
}
