#include "fabrication/fab_check.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <numeric>
#include <thread>
#include <unordered_map>

#include "fabrication/surface_mask.h"
#include "fabrication/turn_clearance.h"
#include "util/parallel_for.h"
#include "util/text_format.h"

namespace cogform {
namespace {


// The closest point of triangle abc to p, and where it lies: 0 inside, 1..3 at a corner (a, b,
// c), 4..6 on an edge (ab, bc, ca). Ericson, Real-Time Collision Detection, 5.1.5.
Eigen::Vector3d ClosestWithRegion(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                  const Eigen::Vector3d& c, int* region) {
  Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return *region = 1, a;
  Eigen::Vector3d bp = p - b;
  double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return *region = 2, b;
  double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return *region = 4, Eigen::Vector3d(a + ab * (d1 / (d1 - d3)));
  Eigen::Vector3d cp = p - c;
  double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return *region = 3, c;
  double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return *region = 6, Eigen::Vector3d(a + ac * (d2 / (d2 - d6)));
  double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return *region = 5, Eigen::Vector3d(b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))));
  double denom = 1.0 / (va + vb + vc);
  *region = 0;
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// A hash grid of points, to find those in a box quickly.
class PointGrid {
 public:
  PointGrid(const std::vector<Eigen::Vector3d>& pts, double cell) : pts_(pts), cell_(cell) {
    for (size_t i = 0; i < pts.size(); ++i) cells_[Key(Cell(pts[i]))].push_back(static_cast<int>(i));
  }
  // visit(point) for the points of the cells that meet the box and whose centre passes
  // cell_wanted(centre): every point of a cell is within cell_radius() of its centre.
  template <typename W, typename F>
  void InBox(const Box3& b, const W& cell_wanted, const F& visit) const {
    Eigen::Vector3i lo = Cell(b.min), hi = Cell(b.max);
    for (int x = lo.x(); x <= hi.x(); ++x)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int z = lo.z(); z <= hi.z(); ++z) {
          auto it = cells_.find(Key(Eigen::Vector3i(x, y, z)));
          if (it == cells_.end() || !cell_wanted(cell_ * (Eigen::Vector3d(x, y, z) + Eigen::Vector3d::Constant(0.5)))) continue;
          for (int i : it->second) visit(pts_[i]);
        }
  }
  double cell_radius() const { return 0.5 * std::sqrt(3.0) * cell_; }

 private:
  Eigen::Vector3i Cell(const Eigen::Vector3d& p) const {
    return Eigen::Vector3i(static_cast<int>(std::floor(p.x() / cell_)), static_cast<int>(std::floor(p.y() / cell_)),
                           static_cast<int>(std::floor(p.z() / cell_)));
  }
  static uint64_t Key(const Eigen::Vector3i& c) {
    return (static_cast<uint64_t>(c.x() & 0x1fffff) << 42) | (static_cast<uint64_t>(c.y() & 0x1fffff) << 21) |
           static_cast<uint64_t>(c.z() & 0x1fffff);
  }
  const std::vector<Eigen::Vector3d>& pts_;
  double cell_;
  std::unordered_map<uint64_t, std::vector<int>> cells_;
};

bool InBox(const Box3& b, const Eigen::Vector3d& p) {
  return (p.array() >= b.min.array()).all() && (p.array() <= b.max.array()).all();
}

std::string At(const Eigen::Vector3d& p) { return Printf("(%.1f, %.1f, %.1f)", p.x(), p.y(), p.z()); }

std::string Mm(double v) { return Printf("%.3f mm", v); }

}  // namespace

struct MeshDistance::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  Mesh mesh;
  std::vector<Eigen::Vector3d> face_normal, vertex_normal;
  std::vector<Eigen::Vector3d> edge_normal;  // per face corner: of the edge from corner k to k + 1
};

namespace {

struct Query {
  const MeshDistance::Impl* impl = nullptr;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d closest = Eigen::Vector3d::Zero();
  int face = -1, region = 0;
};

bool QueryCallback(RTCPointQueryFunctionArguments* args) {
  auto* q = static_cast<Query*>(args->userPtr);
  const auto& m = q->impl->mesh;
  const auto& t = m.triangles[args->primID];
  int region;
  Eigen::Vector3d c = ClosestWithRegion(q->p, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]], &region);
  double d = (c - q->p).norm();
  if (d < q->best) {
    q->best = d, q->closest = c, q->face = static_cast<int>(args->primID), q->region = region;
    args->query->radius = static_cast<float>(d) * 1.0001f + 1e-6f;
    return true;
  }
  return false;
}

}  // namespace

MeshDistance::MeshDistance(const Mesh& mesh, const EdgeCorners* sorted) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.mesh = mesh;
  m.device = rtcNewDevice(nullptr);  // not "threads=1": see ExactShape::Build
  m.scene = rtcNewScene(m.device);
  RTCGeometry g = rtcNewGeometry(m.device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                         std::max<size_t>(1, mesh.vertices.size())));
  for (size_t i = 0; i < mesh.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) vb[3 * i + k] = static_cast<float>(mesh.vertices[i][k]);
  auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
                                                            mesh.triangles.size()));
  for (size_t i = 0; i < mesh.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) ib[3 * i + k] = static_cast<unsigned>(mesh.triangles[i][k]);
  rtcSetGeometryPointQueryFunction(g, QueryCallback);
  rtcCommitGeometry(g);
  rtcAttachGeometry(m.scene, g);
  rtcReleaseGeometry(g);
  rtcCommitScene(m.scene);
  m.vertex_normal.assign(mesh.vertices.size(), Eigen::Vector3d::Zero());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    Eigen::Vector3d n = (b - a).cross(c - a);
    n = n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero();
    m.face_normal.push_back(n);
    const Eigen::Vector3d* v[3] = {&a, &b, &c};
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d e1 = (*v[(k + 1) % 3] - *v[k]), e2 = (*v[(k + 2) % 3] - *v[k]);
      double angle = std::atan2(e1.cross(e2).norm(), e1.dot(e2));
      m.vertex_normal[t[k]] += angle * n;
    }
  }
  // An edge's normal is the sum of its two faces' normals: the face corners sorted by edge put
  // the two sides of each edge next to each other.
  EdgeCorners own;
  if (!sorted) own = SortedEdgeCorners(mesh);
  const EdgeCorners& corners = sorted ? *sorted : own;
  m.edge_normal.assign(corners.size(), Eigen::Vector3d::Zero());
  for (size_t i = 0; i < corners.size();) {
    size_t j = i;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (; j < corners.size() && corners[j].first == corners[i].first; ++j) sum += m.face_normal[corners[j].second / 3];
    for (; i < j; ++i) m.edge_normal[corners[i].second] = sum;
  }
}

MeshDistance::~MeshDistance() {
  if (impl_->scene) rtcReleaseScene(impl_->scene);
  if (impl_->device) rtcReleaseDevice(impl_->device);
}

const Mesh& MeshDistance::mesh() const { return impl_->mesh; }

double MeshDistance::Signed(const Eigen::Vector3d& p, double limit) const {
  if (impl_->mesh.triangles.empty()) return limit;
  Query q;
  q.impl = impl_.get(), q.p = p, q.closest = p;
  RTCPointQuery query;
  query.x = float(p.x()), query.y = float(p.y()), query.z = float(p.z());
  query.radius = static_cast<float>(limit), query.time = 0;
  RTCPointQueryContext ctx;
  rtcInitPointQueryContext(&ctx);
  rtcPointQuery(impl_->scene, &query, &ctx, nullptr, &q);
  if (q.face < 0 || q.best >= limit) return limit;
  const auto& t = impl_->mesh.triangles[q.face];
  Eigen::Vector3d n;
  switch (q.region) {
    case 0: n = impl_->face_normal[q.face]; break;
    case 1: case 2: case 3: n = impl_->vertex_normal[t[q.region - 1]]; break;
    default: {
      n = impl_->edge_normal[3 * q.face + (q.region - 4)];
    }
  }
  return (p - q.closest).dot(n) < 0 ? -q.best : q.best;
}

double MeshDistance::Ray(const Eigen::Vector3d& o, const Eigen::Vector3d& dir) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh;
  rh.ray.org_x = float(o.x()), rh.ray.org_y = float(o.y()), rh.ray.org_z = float(o.z());
  rh.ray.dir_x = float(dir.x()), rh.ray.dir_y = float(dir.y()), rh.ray.dir_z = float(dir.z());
  rh.ray.tnear = 0, rh.ray.tfar = std::numeric_limits<float>::infinity();
  rh.ray.mask = 0xFFFFFFFF, rh.ray.flags = 0, rh.ray.time = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &ctx, &rh);
  return rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? -1 : rh.ray.tfar;
}

namespace {

// How far the simulated poses of a turn may stray from one exact axis (mm), the resolution of the
// clearance over a turn, and the work it may take before the samples are measured instead.
constexpr double kTurnTolerance = 1e-4, kTurnResolution = 0.05;
constexpr size_t kTurnMaxCells = size_t{1} << 28;

// What a user needs to mend a part the cutaways cut apart: each piece apart from the largest, by
// size and place, and the other part nearest it (within 10 mm), whose room to move is what most
// likely cut it loose. The largest pieces first; three at most.
std::string DescribeLoosePieces(const Fabrication& f, size_t p, const std::vector<std::unique_ptr<MeshDistance>>& dist) {
  std::vector<Mesh> pieces = SplitPieces(f.parts[p].mesh);
  std::string out = "part '" + f.parts[p].name + "' is in " + std::to_string(pieces.size()) + " pieces";
  if (pieces.size() < 2) return out;
  std::vector<double> volumes;
  for (const auto& piece : pieces) volumes.push_back(std::abs(SignedVolume(piece)));
  std::vector<size_t> order(pieces.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return volumes[a] > volumes[b]; });
  const double kNear = 10;
  for (size_t n = 1; n < order.size() && n <= 3; ++n) {
    const Mesh& piece = pieces[order[n]];
    const Box3 b = BoundingBox(piece);
    const Eigen::Vector3d size = b.max - b.min;
    out += Printf("%s %.1f mm^3 at %s (%.1f x %.1f x %.1f mm) is cut loose from the rest", n == 1 ? ":" : ";", volumes[order[n]],
                  At(0.5 * (b.min + b.max)).c_str(), size.x(), size.y(), size.z());
    size_t nearest = p;
    double least = kNear;
    const size_t stride = std::max<size_t>(1, piece.vertices.size() / 200);
    for (size_t q = 0; q < f.parts.size(); ++q) {
      if (q == p || !dist[q]) continue;
      for (size_t v = 0; v < piece.vertices.size(); v += stride) {
        const double d = std::abs(dist[q]->Signed(piece.vertices[v], least));
        if (d < least) least = d, nearest = q;
      }
    }
    if (nearest != p) out += Printf(", next to '%s' (%.1f mm away), whose room to move may be what cuts it off", f.parts[nearest].name.c_str(), least);
  }
  if (order.size() > 4) out += Printf("; and %d more", static_cast<int>(order.size()) - 4);
  return out + ": move what cuts it off, or give the shape more material there";
}

}  // namespace

FabChecks CheckFabrication(const Fabrication& f, const FabOptions& options, const Progress& progress) {
  FabChecks out;
  size_t np = f.parts.size();
  std::vector<std::unique_ptr<MeshDistance>> dist(np);
  // Distances of the motion check are not needed beyond reach past what is required; the masks
  // answer the queries that cannot come that close without searching the mesh.
  const double reach = 0.5;
  const double cap = std::max(f.d_gap, 0.01) + reach;
  std::vector<std::unique_ptr<SurfaceMask>> near(np);
  std::vector<Box3> boxes(np);
  out.parts.resize(np);
  // Per part: topology, pieces, self-intersections, the thinnest wall.
  {
    ParallelFor(np, [&](size_t p) {
      const Mesh& m = f.parts[p].mesh;
      PartReport& r = out.parts[p];
      r.name = f.parts[p].name;
      r.triangles = static_cast<int>(m.triangles.size()), r.vertices = static_cast<int>(m.vertices.size());
      EdgeCorners corners = SortedEdgeCorners(m);
      r.topology = CheckMesh(m, corners);
      r.volume_mm3 = r.topology.signed_volume;
      r.area_mm2 = SurfaceArea(m);
      r.box = BoundingBox(m);
      r.pieces = CountPieces(m);
      // Counted when the mesh was made, if it was none (a count above 0 is counted again for where).
      if (f.parts[p].self_intersections != 0) r.self_intersections = CountSelfIntersections(m, &r.self_intersection_at);
      dist[p] = std::make_unique<MeshDistance>(m, &corners);
      near[p] = std::make_unique<SurfaceMask>(m, cap);
      boxes[p] = r.box;
      // Wall thickness: from each vertex straight in to the far side.
      double skip = 0.25 * f.parts[p].voxel_mm;
      r.thinnest_wall_mm = 1e300;
      // Only where the surface is smooth around the vertex: at a sharp edge (a tooth's tip) the
      // ray straight in meets the other face at once, which is no wall.
      std::vector<Eigen::Vector3d> normals(m.vertices.size(), Eigen::Vector3d::Zero());
      std::vector<Eigen::Vector3d> face(m.triangles.size());
      for (size_t fi = 0; fi < m.triangles.size(); ++fi) {
        const auto& t = m.triangles[fi];
        face[fi] = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
        for (int k = 0; k < 3; ++k) normals[t[k]] += face[fi];
      }
      std::vector<double> flatness(m.vertices.size(), 1);
      for (size_t fi = 0; fi < m.triangles.size(); ++fi) {
        if (face[fi].norm() == 0) continue;
        Eigen::Vector3d nf = face[fi].normalized();
        for (int k = 0; k < 3; ++k) {
          int v = m.triangles[fi][k];
          if (normals[v].norm() > 0) flatness[v] = std::min(flatness[v], nf.dot(normals[v].normalized()));
        }
      }
      size_t stride = std::max<size_t>(1, m.vertices.size() / 100000);
      for (size_t v = 0; v < m.vertices.size(); v += stride) {
        if (normals[v].norm() == 0 || flatness[v] < std::cos(M_PI / 6)) continue;
        Eigen::Vector3d in = -normals[v].normalized();
        double hit = dist[p]->Ray(m.vertices[v] + skip * in, in);
        if (hit < 0) continue;
        double wall = hit + skip;
        if (wall < r.thinnest_wall_mm) r.thinnest_wall_mm = wall, r.thinnest_wall_at = m.vertices[v];
      }
      if (r.thinnest_wall_mm == 1e300) r.thinnest_wall_mm = 0;
    });
  }
  for (const auto& r : out.parts) {
    if (!r.topology.is_valid_solid() || r.topology.degenerate_triangles > 0)
      out.failures.push_back("part '" + r.name + "': " + r.topology.Describe());
    if (r.pieces != 1) out.failures.push_back(DescribeLoosePieces(f, static_cast<size_t>(&r - out.parts.data()), dist));
    if (r.self_intersections > 0)
      out.failures.push_back("part '" + r.name + "' intersects itself (" + std::to_string(r.self_intersections) + " pairs of faces, first at " +
                             At(r.self_intersection_at) + ")");
    if (r.thinnest_wall_mm > 0 && r.thinnest_wall_mm < options.min_wall_mm)
      out.thin_walls.push_back("part '" + r.name + "' has a wall of " + Mm(r.thinnest_wall_mm) + " at " + At(r.thinnest_wall_at));
  }
  if (!progress.Update("check the meshes", 1)) return out;

  // Clearance, at the design pose and along the motion.
  std::vector<std::vector<Eigen::Vector3d>> points(np);
  std::vector<std::unique_ptr<PointGrid>> grids(np);
  // A coarse mask per part for whole cells of the other's points: a cell whose centre is not
  // near it (within a cell's radius plus the cap) has no point within the cap.
  std::vector<std::unique_ptr<SurfaceMask>> near_cells(np);
  const double point_cell = 4.0;
  ParallelFor(np, [&](size_t p) {
    points[p] = f.parts[p].mesh.vertices;
    grids[p] = std::make_unique<PointGrid>(points[p], point_cell);
    near_cells[p] = std::make_unique<SurfaceMask>(f.parts[p].mesh, grids[p]->cell_radius() + cap);
  });
  std::vector<PairReport> pairs;
  for (size_t a = 0; a < np; ++a)
    for (size_t b = a + 1; b < np; ++b) {
      PairReport r;
      r.a = static_cast<int>(a), r.b = static_cast<int>(b);
      std::pair<int, int> key(static_cast<int>(a), static_cast<int>(b));
      if (std::find(f.pressed.begin(), f.pressed.end(), key) != f.pressed.end()) r.kind = "pressed";
      else if (std::find(f.meshing.begin(), f.meshing.end(), key) != f.meshing.end()) r.kind = "meshing";
      else r.kind = "clearance";
      double tol = 0.5 * std::max(f.parts[a].voxel_mm, f.parts[b].voxel_mm);
      r.required_mm = r.kind == "meshing" ? 0.01 : f.d_gap - tol;
      pairs.push_back(r);
    }
  out.tolerance_mm = 0.5 * f.voxel_mm;
  const MotionTrack& first = f.parts[0].check_motion;
  size_t runs = first.poses.size();
  for (size_t r = 0; r < runs; ++r) out.poses += first.poses[r].size();
  // Distance of a's points to b and b's to a when b sits at T (a's frame to b's), capped.
  auto measure = [&](size_t a, size_t b, const Eigen::Isometry3d& T, double limit, Eigen::Vector3d* where) {
    double worst = limit;
    Box3 in_b = TransformedBox(boxes[a], T, 0), b_box = boxes[b];
    Box3 overlap;
    overlap.min = in_b.min.cwiseMax(b_box.min) - Eigen::Vector3d::Constant(limit);
    overlap.max = in_b.max.cwiseMin(b_box.max) + Eigen::Vector3d::Constant(limit);
    if (overlap.empty()) return worst;
    Eigen::Isometry3d Ti = T.inverse();
    // b's points near a (in b's frame), measured against a.
    grids[b]->InBox(overlap, [&](const Eigen::Vector3d& c) { return near_cells[a]->Near(Ti * c); }, [&](const Eigen::Vector3d& q) {
      Eigen::Vector3d x = Ti * q;
      if (!near[a]->Near(x)) return;
      double d = dist[a]->Signed(x, worst);
      if (d < worst) worst = d, *where = q;
    });
    // a's points that land in the overlap, measured against b.
    Box3 back = TransformedBox(overlap, Ti, 0);
    grids[a]->InBox(back, [&](const Eigen::Vector3d& c) { return near_cells[b]->Near(T * c); }, [&](const Eigen::Vector3d& q) {
      Eigen::Vector3d x = T * q;
      if (!InBox(overlap, x) || !near[b]->Near(x)) return;
      double d = dist[b]->Signed(x, worst);
      if (d < worst) worst = d, *where = x;
    });
    return worst;
  };
  std::atomic<size_t> done{0};
  ParallelFor(pairs.size(), [&](size_t i) {
    if (progress.cancelled()) return;
    PairReport& pr = pairs[i];
    if (pr.kind == "pressed") return;
    size_t a = pr.a, b = pr.b;
    double limit = std::max(pr.required_mm, 0.0) + reach;
    Eigen::Vector3d where;
    // The design pose (both parts in their frames).
    double d0 = measure(a, b, Eigen::Isometry3d::Identity(), limit, &where);
    if (d0 < pr.worst_mm) pr.worst_mm = d0, pr.run = -1, pr.sample = -1, pr.at = where;
    Eigen::Vector3d centre = boxes[a].center();
    double radius = 0.5 * boxes[a].size().norm();
    const MotionTrack &ta = f.parts[a].check_motion, &tb = f.parts[b].check_motion;
    // A part turning about one axis relative to the other (a wheel in its arch, on its axle): the
    // clearance over every angle of the turn at once (turn_clearance.h). The design pose above
    // says whether one is inside the other; the turn cannot change that while the surfaces stay
    // apart. A pass there passes every sample; anything less is measured at the samples below.
    auto cleared_over_the_turn = [&] {
      if (d0 < pr.required_mm) return false;
      std::vector<Eigen::Isometry3d> relative;
      for (size_t r = 0; r < runs && r < ta.poses.size() && r < tb.poses.size(); ++r)
        for (size_t s = 0; s < ta.poses[r].size() && s < tb.poses[r].size(); ++s)
          relative.push_back(tb.poses[r][s].inverse() * ta.poses[r][s]);
      Eigen::Vector3d pair_centre = 0.5 * (boxes[a].min.cwiseMin(boxes[b].min) + boxes[a].max.cwiseMax(boxes[b].max));
      double pair_radius = 0.5 * (boxes[a].max.cwiseMax(boxes[b].max) - boxes[a].min.cwiseMin(boxes[b].min)).norm();
      if (auto axis = CommonTurnAxis(relative, pair_centre, pair_radius, kTurnTolerance)) {
        TurnClearance turn = ClearanceOverATurn(f.parts[a].mesh, f.parts[b].mesh, *axis, limit, pr.required_mm + kTurnTolerance,
                                                kTurnResolution, kTurnMaxCells);
        double lower = turn.within_reach ? turn.lower_mm - 2 * kTurnTolerance : limit;  // a point and a tilt both off by the tolerance
        if (turn.complete && lower >= pr.required_mm) {
          if (lower < pr.worst_mm) {
            pr.worst_mm = lower, pr.run = PairReport::kEveryAngle, pr.sample = -1, pr.at = turn.at;
            pr.worst_at_most_mm = std::min(turn.upper_mm, d0);
          }
          return true;
        }
      }
      return false;
    };
    // The motion: b's frame from a's at each pose; skipped while the parts cannot have come
    // close since the last measure (conservative advancement).
    const bool cleared = cleared_over_the_turn();
    for (size_t r = 0; !cleared && r < runs && r < ta.poses.size() && r < tb.poses.size(); ++r) {
      double lower = -1e300;  // a bound below the distance since the last measure
      Eigen::Isometry3d last = Eigen::Isometry3d::Identity();
      bool moved = false;
      for (size_t s = 0; s < ta.poses[r].size() && s < tb.poses[r].size(); ++s) {
        Eigen::Isometry3d T = tb.poses[r][s].inverse() * ta.poses[r][s];
        double step = PoseStep(last, T, centre, radius);
        if (s == 0) step = PoseStep(Eigen::Isometry3d::Identity(), T, centre, radius);
        if (step < 1e-9 && s > 0) continue;
        moved = moved || step > 1e-9;
        if (!moved) continue;
        lower -= step;
        last = T;
        if (lower > pr.required_mm) continue;
        double dd = measure(a, b, T, limit, &where);
        lower = dd;
        if (dd < pr.worst_mm) pr.worst_mm = dd, pr.run = static_cast<int>(r), pr.sample = static_cast<int>(s), pr.at = tb.poses[r][s] * where;
      }
    }
    size_t n = ++done;
    if (n % 16 == 0) progress.Update("check the clearances", double(n) / pairs.size());
  });
  for (auto& pr : pairs) {
    if (pr.kind != "pressed" && pr.worst_mm >= std::max(pr.required_mm, 0.0) + reach) continue;  // never within reach
    const std::string &na = f.parts[pr.a].name, &nb = f.parts[pr.b].name;
    if (!pr.is_ok()) {
      std::string when = pr.run < 0 ? "at the design pose" : "at sample " + std::to_string(pr.sample) + " of " +
                                                              (pr.run < static_cast<int>(f.run_names.size()) ? f.run_names[pr.run] : "the motion");
      if (pr.kind == "meshing")
        out.failures.push_back("gears of '" + na + "' and '" + nb + "' interfere: " + Mm(pr.worst_mm) + " " + when + " at " + At(pr.at));
      else
        out.failures.push_back("parts '" + na + "' and '" + nb + "' come " + Mm(pr.worst_mm) + " apart " + when + " at " + At(pr.at) +
                               " (d_gap " + Mm(f.d_gap) + ", allowed down to " + Mm(pr.required_mm) + ")");
    }
    out.pairs.push_back(pr);
  }
  return out;
}

}  // namespace cogform
