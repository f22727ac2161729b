#include "fabrication/render_parts.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

namespace cogform {
namespace {

RTCGeometry AddMesh(RTCDevice device, RTCScene scene, const Mesh& m) {
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                         m.vertices.size()));
  for (size_t i = 0; i < m.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) vb[3 * i + k] = static_cast<float>(m.vertices[i][k]);
  auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
                                                            m.triangles.size()));
  for (size_t i = 0; i < m.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) ib[3 * i + k] = static_cast<unsigned>(m.triangles[i][k]);
  rtcCommitGeometry(g);
  rtcAttachGeometry(scene, g);
  return g;
}

struct Hit {
  float t = std::numeric_limits<float>::infinity();
  unsigned geom = RTC_INVALID_GEOMETRY_ID;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
};

Hit Trace(RTCScene scene, const Eigen::Vector3d& o, const Eigen::Vector3d& dir, float tnear,
          float tfar = std::numeric_limits<float>::infinity()) {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh;
  rh.ray.org_x = float(o.x()), rh.ray.org_y = float(o.y()), rh.ray.org_z = float(o.z());
  rh.ray.dir_x = float(dir.x()), rh.ray.dir_y = float(dir.y()), rh.ray.dir_z = float(dir.z());
  rh.ray.tnear = tnear, rh.ray.tfar = tfar;
  rh.ray.mask = 0xFFFFFFFF, rh.ray.flags = 0, rh.ray.time = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene, &ctx, &rh);
  Hit h;
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return h;
  h.t = rh.ray.tfar, h.geom = rh.hit.geomID;
  h.normal = Eigen::Vector3d(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z).normalized();
  return h;
}

}  // namespace

std::array<uint8_t, 3> PartColour(int k) {
  static const std::array<uint8_t, 3> palette[] = {{230, 120, 40}, {60, 140, 220}, {90, 180, 90}, {200, 70, 90},
                                                   {160, 110, 210}, {230, 190, 50}, {60, 190, 190}, {150, 150, 90}};
  if (k == 0) return {{205, 205, 200}};
  return palette[(k - 1) % 8];
}

RenderView ViewOf(const Box3& box, int width, int height) {
  RenderView v;
  v.width = width, v.height = height;
  v.target = box.center();
  double radius = 0.5 * box.size().norm();
  Eigen::Vector3d dir = Eigen::Vector3d(-0.55, -0.75, 0.42).normalized();
  v.eye = v.target + dir * (radius / std::tan(0.5 * v.fov_deg * M_PI / 180) * 0.8);
  // The roof and the side towards the camera come off: the mechanism shows from above.
  v.section_point = v.target;
  v.section_normal = (Eigen::Vector3d(dir.x(), dir.y(), 0).normalized() + 1.5 * Eigen::Vector3d::UnitZ()).normalized();
  return v;
}

RgbImage RenderParts(const std::vector<RenderedMesh>& meshes, const RenderView& view) {
  RgbImage img(view.width, view.height, 255);
  RTCDevice device = rtcNewDevice(nullptr);
  RTCScene solid = rtcNewScene(device), cut = rtcNewScene(device);
  std::vector<int> solid_ids, cut_ids;
  for (size_t k = 0; k < meshes.size(); ++k) {
    if (!meshes[k].mesh || meshes[k].mesh->triangles.empty()) continue;
    RTCGeometry g = AddMesh(device, meshes[k].sectioned ? cut : solid, *meshes[k].mesh);
    (meshes[k].sectioned ? cut_ids : solid_ids).push_back(static_cast<int>(k));
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(solid);
  rtcCommitScene(cut);
  Eigen::Vector3d fwd = (view.target - view.eye).normalized();
  Eigen::Vector3d right = fwd.cross(view.up).normalized(), up = right.cross(fwd);
  double scale = std::tan(0.5 * view.fov_deg * M_PI / 180);
  Eigen::Vector3d light = (-fwd + 0.6 * up - 0.3 * right).normalized();
  Eigen::Vector3d n_cut = view.section_normal.normalized();
  auto shade = [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < view.width; ++x) {
        double u = (2.0 * (x + 0.5) / view.width - 1) * scale * view.width / view.height;
        double w = (1 - 2.0 * (y + 0.5) / view.height) * scale;
        Eigen::Vector3d dir = (fwd + u * right + w * up).normalized();
        Hit a = Trace(solid, view.eye, dir, 0);
        // The sectioned parts, traced only over the stretch of the ray on the kept side of the
        // plane ((p - section_point) . n <= 0): one trace, however many layers the cut removes.
        Hit b;
        double side = (view.eye - view.section_point).dot(n_cut), along = dir.dot(n_cut);
        double t_plane = along != 0 ? -side / along : (side <= 0 ? -1 : std::numeric_limits<double>::infinity());
        if (side <= 0 && along <= 0) b = Trace(cut, view.eye, dir, 0);                           // kept all along
        else if (side <= 0) b = Trace(cut, view.eye, dir, 0, static_cast<float>(t_plane));       // leaves the kept side
        else if (along < 0) b = Trace(cut, view.eye, dir, static_cast<float>(t_plane));          // enters it

        const Hit* h = a.t <= b.t ? &a : &b;
        if (h->geom == RTC_INVALID_GEOMETRY_ID) continue;
        int part = h == &a ? solid_ids[h->geom] : cut_ids[h->geom];
        Eigen::Vector3d nrm = h->normal;
        bool back = nrm.dot(dir) > 0;
        if (back) nrm = -nrm;
        double lambert = std::max(0.0, nrm.dot(light));
        double k = (back ? 0.45 : 1.0) * (0.35 + 0.65 * lambert);
        uint8_t* px = img.at(x, y);
        for (int c = 0; c < 3; ++c) px[c] = static_cast<uint8_t>(std::clamp(meshes[part].colour[c] * k, 0.0, 255.0));
      }
  };
  unsigned threads = std::max(1u, std::min(std::thread::hardware_concurrency(), 8u));
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t)
    pool.emplace_back(shade, view.height * t / threads, view.height * (t + 1) / threads);
  for (auto& th : pool) th.join();
  rtcReleaseScene(solid);
  rtcReleaseScene(cut);
  rtcReleaseDevice(device);
  return img;
}

}  // namespace cogform
