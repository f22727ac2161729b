#include "geometry/exact_shape.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace cogform {

struct ExactShape::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  Mesh mesh;
};

namespace {

struct ClosestQuery {
  const Mesh* mesh;
  Eigen::Vector3d point;
  Eigen::Vector3d best;
  double best_sq = std::numeric_limits<double>::infinity();
  int best_face = -1;
};

bool ClosestPointCallback(RTCPointQueryFunctionArguments* args) {
  auto* q = static_cast<ClosestQuery*>(args->userPtr);
  const auto& t = q->mesh->triangles[args->primID];
  Eigen::Vector3d c = ClosestPointOnTriangle(q->point, q->mesh->vertices[t[0]],
                                             q->mesh->vertices[t[1]], q->mesh->vertices[t[2]]);
  double sq = (c - q->point).squaredNorm();
  const double radius = args->query->radius;
  // Embree offers every triangle whose box meets the query ball: one beyond the ball's radius is
  // not taken, since a nearer one outside the ball's boxes may not have been offered.
  if (sq < q->best_sq && sq <= radius * radius) {
    q->best_sq = sq;
    q->best = c;
    q->best_face = static_cast<int>(args->primID);
    args->query->radius = static_cast<float>(std::sqrt(sq)) * 1.0001f + 1e-6f;
    return true;  // the query radius shrank
  }
  return false;
}

// A ray that counts every triangle it crosses in one traversal: the filter records each hit's
// distance and refuses it, so Embree looks on past it (a loop of nearest-hit casts traversed the
// tree once per crossing).
struct CrossingContext {
  RTCIntersectContext base;  // first: Embree hands the filter a pointer to it
  std::vector<float>* hits;
};

void RecordCrossing(const RTCFilterFunctionNArguments* args) {
  auto* context = reinterpret_cast<CrossingContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    context->hits->push_back(RTCRayN_tfar(args->ray, args->N, i));
    args->valid[i] = 0;
  }
}

// A ray from origin along direction, looking from t_near on, with no hit yet.
RTCRayHit MakeRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_near) {
  RTCRayHit rh;
  rh.ray.org_x = float(origin.x()); rh.ray.org_y = float(origin.y()); rh.ray.org_z = float(origin.z());
  rh.ray.dir_x = float(direction.x()); rh.ray.dir_y = float(direction.y()); rh.ray.dir_z = float(direction.z());
  rh.ray.tnear = static_cast<float>(t_near);
  rh.ray.tfar = std::numeric_limits<float>::infinity();
  rh.ray.mask = 0xFFFFFFFF;
  rh.ray.flags = 0;
  rh.ray.time = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

}  // namespace

Eigen::Vector3d ClosestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  Eigen::Vector3d bp = p - b;
  double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  Eigen::Vector3d cp = p - c;
  double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

Result<std::unique_ptr<ExactShape>> ExactShape::Build(const Mesh& mesh, Tree tree) {
  if (mesh.triangles.empty()) return MakeError("cannot build exact queries: the mesh is empty");
  std::unique_ptr<ExactShape> shape(new ExactShape);
  shape->impl_ = std::make_unique<Impl>();
  Impl& impl = *shape->impl_;
  impl.mesh = mesh;
  // No "threads=N" here: with TBB, Embree turns that into a process-wide tbb::global_control, so a
  // single shape held open capped every OpenVDB step of the export at one core (its shell took
  // twice as long).
  impl.device = rtcNewDevice(nullptr);
  if (!impl.device) return MakeError("Embree could not create a device");
  impl.scene = rtcNewScene(impl.device);
  rtcSetSceneFlags(impl.scene, RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);  // IsInside counts crossings so
  const RTCBuildQuality quality = tree == Tree::kForQueries ? RTC_BUILD_QUALITY_MEDIUM : RTC_BUILD_QUALITY_LOW;
  rtcSetSceneBuildQuality(impl.scene, quality);
  RTCGeometry geom = rtcNewGeometry(impl.device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                         3 * sizeof(float), mesh.vertices.size()));
  for (size_t i = 0; i < mesh.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) vb[3 * i + k] = static_cast<float>(mesh.vertices[i][k]);
  auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                            3 * sizeof(unsigned), mesh.triangles.size()));
  for (size_t i = 0; i < mesh.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) ib[3 * i + k] = static_cast<unsigned>(mesh.triangles[i][k]);
  rtcSetGeometryPointQueryFunction(geom, ClosestPointCallback);
  rtcSetGeometryBuildQuality(geom, quality);
  rtcCommitGeometry(geom);
  rtcAttachGeometry(impl.scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(impl.scene);
  return shape;
}

ExactShape::~ExactShape() {
  if (impl_) {
    if (impl_->scene) rtcReleaseScene(impl_->scene);
    if (impl_->device) rtcReleaseDevice(impl_->device);
  }
}

Eigen::Vector3d ExactShape::ClosestPoint(const Eigen::Vector3d& p, double* distance, int* face, double within) const {
  ClosestQuery q{&impl_->mesh, p, p};
  for (double radius : {within, std::numeric_limits<double>::infinity()}) {
    if (!(radius > 0)) continue;
    RTCPointQuery query;
    query.x = static_cast<float>(p.x());
    query.y = static_cast<float>(p.y());
    query.z = static_cast<float>(p.z());
    // A float's rounding of the point and the radius: a triangle at the bound is still found.
    query.radius = std::isinf(radius) ? std::numeric_limits<float>::infinity() : static_cast<float>(radius * 1.0001 + 1e-4);
    query.time = 0;
    RTCPointQueryContext context;
    rtcInitPointQueryContext(&context);
    rtcPointQuery(impl_->scene, &query, &context, nullptr, &q);
    if (q.best_face >= 0 || std::isinf(radius)) break;
  }
  if (distance) *distance = std::sqrt(q.best_sq);
  if (face) *face = q.best_face;
  return q.best;
}

bool ExactShape::Raycast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double* t,
                         double t_near) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh = MakeRay(origin, direction, t_near);
  rtcIntersect1(impl_->scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  if (t) *t = rh.ray.tfar;
  return true;
}

bool ExactShape::IsInside(const Eigen::Vector3d& p) const {
  // Hits closer than a micrometre to the one before (or to p) are one crossing: a ray through an
  // edge or a vertex meets every triangle there at the same distance.
  constexpr double kRayStepMm = 1e-3;
  static const Eigen::Vector3d kDirections[5] = {
      Eigen::Vector3d(0.5773, 0.5774, 0.5775).normalized(), Eigen::Vector3d(-0.3141, 0.8660, -0.3889).normalized(),
      Eigen::Vector3d(0.7071, -0.6124, 0.3536).normalized(), Eigen::Vector3d(-0.2673, -0.5345, -0.8018).normalized(),
      Eigen::Vector3d(0.9129, 0.1826, -0.3651).normalized()};
  std::vector<float> hits;
  int inside_votes = 0, outside_votes = 0;
  for (const auto& dir : kDirections) {
    hits.clear();
    CrossingContext context;
    rtcInitIntersectContext(&context.base);
    context.base.filter = RecordCrossing;
    context.hits = &hits;
    RTCRayHit rh = MakeRay(p, dir, kRayStepMm);
    rtcIntersect1(impl_->scene, &context.base, &rh);
    std::sort(hits.begin(), hits.end());
    int crossings = 0;
    double last = 0;
    for (float t : hits)
      if (t > last + kRayStepMm) ++crossings, last = t;
    // Five votes, the majority wins: the count stops at three alike.
    if (crossings % 2 == 1 ? ++inside_votes >= 3 : ++outside_votes >= 3) break;
  }
  return inside_votes >= 3;
}

double ExactShape::SignedDistance(const Eigen::Vector3d& p, double within) const {
  double d;
  ClosestPoint(p, &d, nullptr, within);
  return IsInside(p) ? -d : d;
}

}  // namespace cogform
