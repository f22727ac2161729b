#include "fabrication/assembly.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "constraints/expand_template.h"
#include "fabrication/component_solid.h"
#include "fabrication/fab_check.h"
#include "fabrication/polygon2d.h"
#include "fabrication/swept_cutaway.h"
#include "model/connection_catalogue.h"
#include "util/parallel_for.h"

namespace cogform {
namespace {

using K = ComponentKind;

double Now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

class StageTimer {
 public:
  explicit StageTimer(Fabrication* f) : f_(f), start_(Now()) {}
  void Done(const std::string& name) {
    double now = Now();
    f_->stages.push_back({name, now - start_});
    start_ = now;
  }

 private:
  Fabrication* f_;
  double start_;
};

// The solid of a moving part of the shape: the shape's solid on the inner side of its planes.
struct Region {
  const SdfGrid* shape = nullptr;
  std::vector<CutPlane> planes;
  Box3 box;  // the shape's box clipped by nothing (a bound)
  double Planes(const Eigen::Vector3d& p) const {
    double d = -1e300;
    for (const auto& c : planes) d = std::max(d, -(p - c.point).dot(c.normal));
    return d;
  }
  double operator()(const Eigen::Vector3d& p) const { return std::max(shape->Distance(p.data()), Planes(p)); }
};

MotionTracks StillTracks(int components, size_t shape_parts) {
  MotionTracks t;
  t.components.assign(components, StillTrack());
  t.shape_parts.assign(shape_parts, StillTrack());
  t.run_names = {"no drivers: everything still"};
  t.run_inputs = {{0.0}};
  return t;
}

// The voxel a part is made at: fine enough for its smallest feature (teeth, eyes, bores).
double PartVoxel(const MechanismTemplate& t, const Design& d, const std::vector<int>& members,
                 const std::vector<SolidPlan>& solids, bool has_bore, double h, double d_gap) {
  double v = h;
  for (int i : members) {
    const double* s = d.parts[i].s;
    switch (t.components[i].kind) {
      case K::kSpurGear: case K::kBevelGear: case K::kEllipticGear:
        v = std::min(v, solids[i].module / 6);
        break;
      case K::kBar: case K::kRod:
        v = std::min(v, s[slot::kBarWidth] / 4);
        break;
      case K::kPropeller:
        v = std::min(v, std::clamp(0.3 * s[slot::kLength], 0.8, 2.0) / 3);
        break;
      default:
        v = std::min(v, std::max(0.1, s[slot::kRadius] / 3));
    }
  }
  if (has_bore) v = std::min(v, std::max(d_gap, 0.1) / 2);
  return std::clamp(v, 0.05, h);
}

// A component's solid as a grid: its solids of revolution from their exact distances, the other
// shells from their triangles.
Result<FabGrid> SolidGrid(const ComponentSolid& solid, double voxel, const Progress& progress, const std::string& stage) {
  std::vector<FabGrid::Solid> exact;
  std::vector<bool> is_exact(solid.shells.size(), false);
  for (const RevolvedShell& r : solid.revolved) {
    exact.push_back({[&r](const Eigen::Vector3d& x) { return r.Distance(x); }, r.Bounds()});
    is_exact[r.shell] = true;
  }
  FabGrid out = FabGrid::Empty(voxel);
  if (!exact.empty()) {
    auto g = FabGrid::FromSolids(exact, voxel, progress, stage);
    if (!g) return g.error();
    out = std::move(*g);
  }
  for (const ExtrudedShell& e : solid.extruded) {
    if (!FabGrid::PrismAlongGridAxis(e.outline, e.frame, e.z0, e.z1)) continue;  // its triangles, below
    auto g = FabGrid::FromPrism(e.outline, e.frame, e.z0, e.z1, voxel);
    if (!g) return MakeError(stage + ": " + g.error().message);
    out.Union(std::move(*g));
    is_exact[e.shell] = true;
  }
  for (size_t k = 0; k < solid.shells.size(); ++k) {
    if (is_exact[k]) continue;
    auto g = FabGrid::FromMesh(solid.shells[k], voxel, 0, progress, stage);
    if (!g) return g.error();
    out.Union(std::move(*g));
  }
  return out;
}

// Volume (mm^3) of what `cut` removes from `from`, estimated on a lattice of step 2 h.
double RemovedVolume(const FabGrid& cut, const FabGrid& from) {
  Box3 b = cut.Bounds();
  if (b.empty()) return 0;
  double step = 2 * cut.voxel();
  FabGrid::Sampler sc(cut), sf(from);
  size_t inside = 0;
  for (double x = b.min.x(); x <= b.max.x(); x += step)
    for (double y = b.min.y(); y <= b.max.y(); y += step)
      for (double z = b.min.z(); z <= b.max.z(); z += step) {
        Eigen::Vector3d p(x, y, z);
        if (sc(p) < 0 && sf(p) < 0) ++inside;
      }
  return inside * step * step * step;
}

std::vector<Eigen::Vector3d> AxisPoints(const Design& d, int i) {
  return {d.position(i), d.position(i) + d.axis(i).normalized()};
}

// Points on a cylinder's surface: rings at both faces and the middle, and the face centres.
std::vector<Eigen::Vector3d> CylinderPoints(const Primitive& c) {
  std::vector<Eigen::Vector3d> pts;
  for (double z : {-c.b, 0.0, c.b}) {
    for (int k = 0; k < 16; ++k)
      pts.push_back(c.pose * Eigen::Vector3d(c.a * std::cos(M_PI * k / 8), c.a * std::sin(M_PI * k / 8), z));
    if (z != 0) pts.push_back(c.pose * Eigen::Vector3d(0, 0, z));
  }
  return pts;
}

bool Clear(const std::vector<Obstacle>& obstacles, const std::vector<Eigen::Vector3d>& pts,
           const std::vector<std::string>& except, double margin) {
  for (const auto& p : pts)
    for (const auto& o : obstacles) {
      if (std::find(except.begin(), except.end(), o.owner) != except.end()) continue;
      if (!o.box.empty() && ((p.array() < o.box.min.array()).any() || (p.array() > o.box.max.array()).any())) continue;
      if (o.distance(p) < margin) return false;
    }
  return true;
}

Obstacle ObstacleOfGrid(const std::string& owner, const FabGrid& grid, double reach) {
  auto sampler = std::make_shared<FabGrid::Sampler>(grid);
  Box3 box = grid.Bounds();
  if (!box.empty()) box.Extend(box.min - Eigen::Vector3d::Constant(reach)), box.Extend(box.max + Eigen::Vector3d::Constant(reach));
  return {owner, [sampler](const Eigen::Vector3d& p) { return (*sampler)(p); }, box};
}

Obstacle ObstacleOfPrimitives(const std::string& owner, const std::vector<Primitive>& prims, double reach) {
  Box3 box;
  for (const auto& p : prims) {
    Box3 b = p.Bounds();
    if (!b.empty()) box.Extend(b.min), box.Extend(b.max);
  }
  if (!box.empty()) box.Extend(box.min - Eigen::Vector3d::Constant(reach)), box.Extend(box.max + Eigen::Vector3d::Constant(reach));
  return {owner, [prims](const Eigen::Vector3d& p) {
            double d = 1e300;
            for (const auto& q : prims) d = std::min(d, q.Distance(p));
            return d;
          }, box};
}

}  // namespace

Result<Fabrication> Fabricate(const FabInput& in, const Progress& progress) {
  const MechanismTemplate& t = *in.mechanism;
  const Design& d = *in.design;
  const TargetShape& shape = *in.shape;
  const FabOptions& o = in.options;
  const ShapeSegmentation* seg = in.segmentation;
  Fabrication f;
  StageTimer timer(&f);
  f.d_O = t.fabrication.shell_thickness, f.d_gap = t.fabrication.min_gap, f.solid = o.solid;
  if (shape.mesh.triangles.empty() || !shape.exact || !shape.grid) return MakeError("the target shape is empty");
  Box3 shape_box = BoundingBox(shape.mesh);
  double h = o.VoxelFor(shape_box.size().maxCoeff(), f.d_O);
  f.voxel_mm = h;
  auto valid = o.Validate(h, f.d_O, f.d_gap, &f.warnings);
  if (!valid) return valid.error();
  int n = static_cast<int>(t.components.size());
  double d_gap = f.d_gap, tol = o.chord_tolerance_mm;

  // 1. What each component's solid is.
  auto solids_or = PlanSolids(t, d, o, d_gap);
  if (!solids_or) return solids_or.error();
  const std::vector<SolidPlan>& solids = *solids_or;
  for (const ComponentSpec& c : t.components)
    if (c.kind != K::kGroundPlane && c.kind != K::kMotor && !solids[&c - &t.components[0]].is_printed)
      f.notes.push_back(c.id + ": not printed (" + solids[&c - &t.components[0]].not_printed + ")");
  if (seg)
    for (const auto& p : seg->parts)
      if (p.SolverPlanes().empty())
        return MakeError("shape part '" + p.name + "' is given by face labels whose border is not planar: the export cuts " +
                         "parts along planes; give it cutting planes in the segmentation");
  if (!progress.Update("plan", 1)) return Progress::CancelledError();
  timer.Done("plan the solids");

  // 2. The motion: poses for the sweeps, and a denser set for the check, simulated side by side.
  SimulationOptions gen_options, check_options;
  gen_options.check_motion = check_options.check_motion = false;
  gen_options.segmentation = check_options.segmentation = seg;
  check_options.samples = gen_options.samples * o.check_density;
  f.generation_samples = gen_options.samples, f.check_samples = check_options.samples;
  std::vector<Eigen::Vector3d> normals;
  for (const auto& s : solids) normals.push_back(s.plate_normal);
  size_t shape_parts = seg ? seg->parts.size() : 0;
  MotionTracks tracks = StillTracks(n, shape_parts), check_tracks = StillTracks(n, shape_parts);
  if (!t.drivers.empty()) {
    Result<SimulationResult> check_sim = MakeError("not run");
    std::thread checker([&] { check_sim = SimulateMechanism(t, d, &shape, check_options); });
    auto gen_sim = SimulateMechanism(t, d, &shape, gen_options);
    checker.join();
    if (!gen_sim) return gen_sim.error();
    if (!check_sim) return check_sim.error();
    tracks = TracksFromSimulation(t, d, *gen_sim, normals);
    check_tracks = TracksFromSimulation(t, d, *check_sim, normals);
  }
  f.run_names = tracks.run_names;
  if (!progress.Update("motion", 1)) return Progress::CancelledError();
  timer.Done("simulate the motion");

  // 3. Which parts are printed.
  PartPlan plan = PlanParts(t, d, solids, tracks, seg, o, d_gap);
  f.joints = plan.joints;
  f.notes.insert(f.notes.end(), plan.notes.begin(), plan.notes.end());
  for (const auto& j : plan.joints) f.notes.push_back(j.why);

  // 4. The solids, and the primitives that hold them.
  std::vector<ComponentSolid> component_solids(n);
  std::vector<std::vector<Primitive>> envelopes(n);
  {
    std::vector<std::string> errors(n);
    ParallelFor(n, [&](size_t i) {
      auto m = BuildSolid(t, d, static_cast<int>(i), solids[i], o);
      if (!m) errors[i] = m.error().message;
      else component_solids[i] = std::move(*m);
    });
    for (const auto& e : errors)
      if (!e.empty()) return MakeError(e);
    for (int i = 0; i < n; ++i) envelopes[i] = SolidEnvelope(t, d, i, solids[i], component_solids[i].shells);
  }
  if (!progress.Update("component solids", 1)) return Progress::CancelledError();
  timer.Done("build the component solids");

  // 5. The shell.
  auto shell = BuildShell(shape.mesh, h, f.d_O, o.solid, o.cache_dir, progress);
  if (!shell) return shell.error();
  f.shell = std::move(*shell);
  timer.Done(f.shell.from_cache ? "shape grid and shell (cached)" : "shape grid and shell");

  // 6. Cutaways of the body: every physical component outside it, swept in the world (the body
  // never moves), and every moving part of the shape.
  const double grow = d_gap + 0.5 * h;
  auto motion_of = [&](int i) -> const MotionTrack& {
    return plan.part_of[i] > 0 ? plan.parts[plan.part_of[i]].motion : tracks.components[i];
  };
  std::vector<int> body_cut_index;  // cutaways that belong to the body
  // A sweep that stays deep inside the cavity cuts nothing from the shell; it is swept coarser
  // (twice the voxel, a chord tolerance of one voxel), for the fixations to keep clear of.
  auto reaches_shell = [&](const std::vector<Primitive>& prims, const SweepPlan& sp) {
    for (const auto& pose : sp.poses)
      for (const auto& pr : prims)
        for (const auto& [c, r] : pr.Moved(pose.pose).CoveringBalls())
          if (shape.grid->Distance(c.data()) + r + grow + pose.grow > -(f.d_O + 2 * h)) return true;
    return false;
  };
  for (int i = 0; i < n; ++i) {
    if (t.components[i].kind == K::kGroundPlane || plan.part_of[i] == 0 || envelopes[i].empty()) continue;
    SweepPlan sp = PlanSweep(motion_of(i), ShapeOf(envelopes[i]), tol);
    bool cuts_shell = o.solid || reaches_shell(envelopes[i], sp);
    double voxel = h;
    if (!cuts_shell) {
      sp = PlanSweep(motion_of(i), ShapeOf(envelopes[i]), std::max(tol, h));
      voxel = 2 * h;
    }
    auto g = SweepPrimitives(envelopes[i], sp, grow, voxel, progress, "cutaway " + t.components[i].id);
    if (!g) return g.error();
    CutawayRecord rec;
    rec.owner = t.components[i].id, rec.cuts = "body", rec.poses = sp.poses.size(), rec.source_poses = sp.source_poses;
    rec.chord_bound_mm = sp.max_grow, rec.growth_mm = grow, rec.grid = std::move(*g), rec.is_subtracted = cuts_shell;
    body_cut_index.push_back(static_cast<int>(f.cutaways.size()));
    f.cutaways.push_back(std::move(rec));
  }
  std::vector<Region> regions(plan.parts.size());
  for (size_t p = 0; p < plan.parts.size(); ++p) {
    const PlannedPart& part = plan.parts[p];
    if (part.shape_part < 0) continue;
    const ShapePart& sp = seg->parts[part.shape_part];
    Region& r = regions[p];
    r.shape = shape.grid.get();
    r.planes = sp.SolverPlanes();
    // The part's box: the shape's vertices on the inner side of its planes.
    for (const auto& v : shape.mesh.vertices)
      if (r.Planes(v) <= h) r.box.Extend(v);
    if (r.box.empty()) return MakeError("shape part '" + sp.name + "' holds none of the shape");
    r.box.Extend(r.box.min - Eigen::Vector3d::Constant(h)), r.box.Extend(r.box.max + Eigen::Vector3d::Constant(h));
    SweptShape ss;
    ss.centre = r.box.center();
    ss.radius = 0.5 * r.box.size().norm();
    SweepPlan plan_sweep = PlanSweep(part.motion, ss, tol);
    std::vector<FabGrid::Solid> posed;
    for (const auto& pose : plan_sweep.poses) {
      Eigen::Isometry3d inverse = pose.pose.inverse();
      double g = grow + pose.grow;
      Box3 b;
      for (int c = 0; c < 8; ++c) {
        Eigen::Vector3d corner((c & 1) ? r.box.max.x() : r.box.min.x(), (c & 2) ? r.box.max.y() : r.box.min.y(),
                               (c & 4) ? r.box.max.z() : r.box.min.z());
        b.Extend(pose.pose * corner);
      }
      b.Extend(b.min - Eigen::Vector3d::Constant(g)), b.Extend(b.max + Eigen::Vector3d::Constant(g));
      Region region = r;
      posed.push_back({[region, inverse, g](const Eigen::Vector3d& x) { return region(inverse * x) - g; }, b});
    }
    auto g = FabGrid::FromSolids(posed, h, progress, "cutaway " + part.name);
    if (!g) return g.error();
    CutawayRecord rec;
    rec.owner = part.name, rec.cuts = "body", rec.poses = plan_sweep.poses.size(), rec.source_poses = plan_sweep.source_poses;
    rec.chord_bound_mm = plan_sweep.max_grow, rec.growth_mm = grow, rec.grid = std::move(*g);
    body_cut_index.push_back(static_cast<int>(f.cutaways.size()));
    f.cutaways.push_back(std::move(rec));
  }
  timer.Done("sweep the body's cutaways");

  // 7. Relative cutaways of each moving part of the shape: everything else, seen from it.
  std::vector<std::vector<int>> part_cuts(plan.parts.size());
  for (size_t p = 0; p < plan.parts.size(); ++p) {
    const PlannedPart& part = plan.parts[p];
    if (part.shape_part < 0) continue;
    Box3 reach = regions[p].box;
    for (int i = 0; i < n; ++i) {
      if (t.components[i].kind == K::kGroundPlane || plan.part_of[i] == static_cast<int>(p) || envelopes[i].empty()) continue;
      const MotionTrack& other = plan.part_of[i] >= 0 ? plan.parts[plan.part_of[i]].motion : tracks.components[i];
      MotionTrack rel = Relative(part.motion, other);
      SweepPlan sp = PlanSweep(rel, ShapeOf(envelopes[i]), tol);
      // Only sweeps that come near the part.
      bool near = false;
      for (const auto& pose : sp.poses) {
        for (const auto& e : envelopes[i]) {
          Box3 b = e.Moved(pose.pose).Bounds();
          if (!b.empty() && (b.min.array() <= reach.max.array() + grow).all() && (b.max.array() >= reach.min.array() - grow).all())
            near = true;
        }
        if (near) break;
      }
      if (!near) continue;
      auto g = SweepPrimitives(envelopes[i], sp, grow, h, progress, "cutaway " + t.components[i].id + " in " + part.name);
      if (!g) return g.error();
      CutawayRecord rec;
      rec.owner = t.components[i].id, rec.cuts = part.name, rec.poses = sp.poses.size(), rec.source_poses = sp.source_poses;
      rec.chord_bound_mm = sp.max_grow, rec.growth_mm = grow, rec.grid = std::move(*g);
      part_cuts[p].push_back(static_cast<int>(f.cutaways.size()));
      f.cutaways.push_back(std::move(rec));
    }
  }
  // Moving parts of the shape against each other: the later one keeps d_gap from every pose of
  // the earlier one (two legs cut apart by one plane would otherwise touch there).
  for (size_t p = 0; p < plan.parts.size(); ++p)
    for (size_t q = p + 1; q < plan.parts.size(); ++q) {
      if (plan.parts[p].shape_part < 0 || plan.parts[q].shape_part < 0) continue;
      MotionTrack rel = Relative(plan.parts[q].motion, plan.parts[p].motion);
      SweptShape ss;
      ss.centre = regions[p].box.center();
      ss.radius = 0.5 * regions[p].box.size().norm();
      SweepPlan sp = PlanSweep(rel, ss, tol);
      std::vector<FabGrid::Solid> posed;
      for (const auto& pose : sp.poses) {
        Eigen::Isometry3d inverse = pose.pose.inverse();
        double g = grow + pose.grow;
        Box3 b = TransformedBox(regions[p].box, pose.pose, g);
        if ((b.min.array() > regions[q].box.max.array()).any() || (b.max.array() < regions[q].box.min.array()).any()) continue;
        Region region = regions[p];
        posed.push_back({[region, inverse, g](const Eigen::Vector3d& x) { return region(inverse * x) - g; }, b});
      }
      if (posed.empty()) continue;
      auto g = FabGrid::FromSolids(posed, h, progress, "cutaway " + plan.parts[p].name + " in " + plan.parts[q].name);
      if (!g) return g.error();
      CutawayRecord rec;
      rec.owner = plan.parts[p].name, rec.cuts = plan.parts[q].name, rec.poses = posed.size(), rec.source_poses = sp.source_poses;
      rec.chord_bound_mm = sp.max_grow, rec.growth_mm = grow, rec.grid = std::move(*g);
      part_cuts[q].push_back(static_cast<int>(f.cutaways.size()));
      f.cutaways.push_back(std::move(rec));
    }
  timer.Done("sweep the shape parts' cutaways");

  // 8. Fixations.
  double strut_reach = 0.5 * o.strut_mm * std::sqrt(2.0) + h;
  StrutSearch body_search;
  body_search.shape = shape.exact.get();
  body_search.shell_mm = o.solid ? 0 : f.d_O;
  body_search.width_mm = o.strut_mm;
  body_search.max_length_mm = o.max_strut_mm;
  body_search.step_mm = std::max(0.25, h);
  for (int k : body_cut_index) body_search.obstacles.push_back(ObstacleOfGrid(f.cutaways[k].owner, f.cutaways[k].grid, strut_reach));
  for (int i : plan.parts[0].components)
    body_search.obstacles.push_back(ObstacleOfPrimitives(t.components[i].id, envelopes[i], strut_reach));
  std::vector<Fixation> body_fix;
  std::vector<Primitive> openings;
  auto held_by_wall = [&](int i) {
    // A part that reaches into the shell's wall is held there.
    Eigen::Vector3d x = d.position(i), a = d.axis(i).normalized();
    double r, half;
    ProxyDimensions(t.components[i].kind, d.parts[i].s, &r, &half);
    for (double s = -half; s <= half + 1e-9; s += std::max(0.25, half / 20))
      if (shape.grid->Distance((x + s * a).eval().data()) > -(f.d_O + 0.5 * h)) return true;
    return false;
  };
  // Holding a round shaft at its ends (FABRICATION.md 5.6): at each end that does not reach the
  // shell's wall, the first place from the end inwards where a strut gets through, or past the
  // end when the shaft carries parts right to it (the shaft is printed that much longer, and a note
  // says so). A shaft that turns in place gets a bearing there (a collar round its bore) and, held
  // at one end only, a longer one. One end held is enough; none is a named failure.
  struct Held {
    std::vector<Fixation> fixations;
    double extend[2] = {0, 0};
    std::string note;
  };
  auto hold_shaft = [&](int i, bool turns) -> Result<Held> {
    Held held;
    const std::string& id = t.components[i].id;
    Eigen::Vector3d x = d.position(i), a = d.axis(i).normalized();
    const double* s = d.parts[i].s;
    double half = 0.5 * s[slot::kLength], r = s[slot::kRadius];
    double block_half = 0.5 * std::max(o.strut_mm, 2 * o.wall_mm);
    double collar = turns ? r + d_gap + o.wall_mm : r;
    std::string failed[2];
    int ends_held = 0;
    std::vector<std::pair<int, double>> found;  // (end, station) with a strut
    std::vector<std::string> on_it = {id};      // the shaft, and what turns or slides on it
    for (const auto& cn : t.connections)
      if ((cn.type == ConnectionType::kFix || cn.type == ConnectionType::kSlide) && cn.b == i) on_it.push_back(t.components[cn.a].id);
    for (auto [handle, pin] : HandlesOnPins(t))
      if (pin == i) on_it.push_back(t.components[handle].id);
    for (int end = -1; end <= 1; end += 2) {
      Eigen::Vector3d tip = x + end * half * a;
      if (shape.grid->Distance(tip.data()) > -(f.d_O + 0.5 * h)) {
        Fixation w;
        w.owner = id, w.kind = "wall", w.anchor = tip;
        held.fixations.push_back(w);
        ++ends_held;
        continue;
      }
      std::string why = "no free length near its end, nor room to lengthen it";
      std::vector<double> stations;
      for (double along = half - block_half; along >= 0; along -= 0.5) stations.push_back(along);
      for (double ext = 0.5; ext <= 4 * block_half + 2 * d_gap; ext += 0.5) stations.push_back(half + ext - block_half);
      bool done = false;
      for (double along : stations) {
        Eigen::Vector3d q = x + end * along * a;
        // The collar must keep clear of the rest, and the shaft where it is lengthened of all but
        // what turns on it (their sweeps, grown by d_gap, reach just past the shaft's end).
        std::vector<Eigen::Vector3d> pts = CylinderPoints(Primitive::Cylinder(q, a, collar, block_half));
        if (along + block_half > half) {
          auto more = CylinderPoints(Primitive::Cylinder(x + end * 0.5 * (half + along + block_half) * a, a, r,
                                                         0.5 * (along + block_half - half)));
          if (!Clear(body_search.obstacles, more, on_it, 0.5 * h)) continue;
        }
        if (!Clear(body_search.obstacles, pts, {id}, 0.5 * h)) continue;
        auto st = FindStrut(body_search, id, q, StrutDirections(*shape.exact, q, &a), collar + 0.1);
        if (!st) {
          why = st.error().message;
          continue;
        }
        st->kind = turns ? "bearing" : "strut";
        held.fixations.push_back(*st);
        found.push_back({end, along});
        held.extend[end > 0] = std::max(0.0, along + block_half - half);
        done = true;
        break;
      }
      if (!done) failed[end > 0] = why;
      else ++ends_held;
    }
    if (ends_held == 0) return MakeError("'" + id + "' cannot be held: at its - end " + failed[0] + "; at its + end " + failed[1]);
    // The bearings' collars, the longer one when the axle is held at one place only: as long as it
    // stays clear, up to three times the axle's diameter.
    bool alone = ends_held == 1 && found.size() == 1;
    for (size_t k = 0; k < found.size() && turns; ++k) {
      auto [end, along] = found[k];
      double length_half = block_half;
      if (alone)
        for (double l = block_half + 0.5; l <= 3 * r && along - (l - block_half) >= 0; l += 0.5) {
          Eigen::Vector3d q = x + end * (along - (l - block_half)) * a;
          if (!Clear(body_search.obstacles, CylinderPoints(Primitive::Cylinder(q, a, collar, l)), {id}, 0.5 * h)) break;
          length_half = l;
        }
      Fixation& fx = held.fixations[held.fixations.size() - found.size() + k];
      fx.solids.push_back(Primitive::Cylinder(x + end * (along - (length_half - block_half)) * a, a, collar, length_half));
      if (alone) {
        char buf[240];
        std::snprintf(buf, sizeof buf, "'%s' turns in one bearing %.1f mm long at its %s end (at its %s end %s)", id.c_str(),
                      2 * length_half, end > 0 ? "+" : "-", end > 0 ? "-" : "+", failed[end > 0 ? 0 : 1].c_str());
        held.note = buf;
      }
    }
    if (alone && !turns)
      held.note = "'" + id + "' is held at one end only (at its other end " + failed[found[0].first > 0 ? 0 : 1] + ")";
    return held;
  };
  // A shaft printed longer: its solid, what it sweeps and the bores it turns in grow with it.
  std::vector<std::array<double, 2>> printed_longer(n, {0.0, 0.0});  // mm at its - and + ends
  auto lengthen = [&](int i, const double extend[2]) -> Status {
    if (extend[0] <= 0 && extend[1] <= 0) return Ok{};
    printed_longer[i] = {extend[0], extend[1]};  // hold_shaft's, never negative
    Eigen::Vector3d x = d.position(i), a = d.axis(i).normalized();
    double half = 0.5 * d.parts[i].s[slot::kLength], r = d.parts[i].s[slot::kRadius];
    ComponentSolid longer;
    Status made = longer.AddCylinder(FrameAlong(x, a), r, -half - extend[0], half + extend[1]);
    if (!made) return MakeError("'" + t.components[i].id + "': " + made.error().message);
    component_solids[i] = std::move(longer);
    envelopes[i] = SolidEnvelope(t, d, i, solids[i], component_solids[i].shells);
    char buf[200];
    std::snprintf(buf, sizeof buf, "'%s' is printed %.1f mm longer at its - end and %.1f mm at its + end, to be held",
                  t.components[i].id.c_str(), extend[0], extend[1]);
    f.notes.push_back(buf);
    for (auto& ob : body_search.obstacles)
      if (ob.owner == t.components[i].id && plan.part_of[i] == 0) ob = ObstacleOfPrimitives(ob.owner, envelopes[i], strut_reach);
    for (int k : body_cut_index)
      if (f.cutaways[k].owner == t.components[i].id) {
        SweepPlan sp = PlanSweep(motion_of(i), ShapeOf(envelopes[i]), tol);
        auto g = SweepPrimitives(envelopes[i], sp, grow, h, progress, "cutaway " + t.components[i].id);
        if (!g) return g.error();
        f.cutaways[k].grid = std::move(*g);
        for (auto& ob : body_search.obstacles)
          if (ob.owner == t.components[i].id) ob = ObstacleOfGrid(ob.owner, f.cutaways[k].grid, strut_reach);
      }
    return Ok{};
  };
  // Motor holders and the openings to put the motors in (7.6), before any strut: every strut,
  // the holder's own too, keeps out of the openings.
  for (int i = 0; i < n; ++i) {
    const ComponentSpec& c = t.components[i];
    if (c.kind != K::kMotor) continue;
    const double* s = d.parts[i].s;
    Eigen::Vector3d x = d.position(i), a = d.axis(i).normalized();
    double cavity = s[slot::kRadius] + d_gap, outer = cavity + o.wall_mm;
    Fixation holder;
    holder.owner = c.id, holder.kind = "holder", holder.anchor = x, holder.direction = a;
    // A tube round the motor, closed at the shaft's face (the shaft's own cutaway makes its hole).
    holder.solids.push_back(Primitive::Cylinder(x + 0.5 * o.wall_mm * a, a, outer, 0.5 * s[slot::kLength] + d_gap + 0.5 * o.wall_mm));
    body_fix.push_back(holder);
    // The opening: out of the motor's back along its axis, or else sideways.
    StrutSearch open = body_search;
    open.width_mm = 2 * cavity;
    open.max_length_mm = std::max(o.max_strut_mm, 2 * s[slot::kLength]);
    std::vector<std::string> own = {c.id};
    for (const auto& cn : t.connections)
      if (cn.a == i && cn.type == ConnectionType::kFix) own.push_back(t.components[cn.b].id);
    open.obstacles.clear();
    for (const auto& ob : body_search.obstacles)
      if (std::find(own.begin(), own.end(), ob.owner) == own.end()) open.obstacles.push_back(ob);
    std::vector<Eigen::Vector3d> back = {-a};
    auto way = FindStrut(open, c.id, x, back, 0.5 * s[slot::kLength] + d_gap);
    bool along_axis = way.ok();
    if (!way) way = FindStrut(open, c.id, x, StrutDirections(*shape.exact, x, &a), cavity);
    if (way) {
      // Out of the back, a round hole the motor's size; sideways, a slot as wide as it.
      Primitive box = way->solids.front();
      double reach = way->length + f.d_O + 1.0;
      if (along_axis) box = Primitive::Cylinder(x - 0.5 * reach * a, a, cavity, 0.5 * reach);
      else box.a += 0.5 * (f.d_O + 1.0), box.pose.translation() += 0.5 * (f.d_O + 1.0) * way->direction;
      openings.push_back(box);
      Primitive keep_out = box;
      keep_out.grow = d_gap;
      body_search.obstacles.push_back(ObstacleOfPrimitives("the opening for " + c.id, {keep_out}, strut_reach));
      f.notes.push_back("motor '" + c.id + "' goes in through an opening of " + std::to_string(static_cast<int>(std::lround(2 * cavity))) +
                        " mm, " + std::to_string(static_cast<int>(std::lround(way->length))) + " mm long");
    } else {
      f.warnings.push_back("motor '" + c.id + "' has no straight way in from outside: split the body (--split-plane) to put it in");
    }
  }
  for (int i = 0; i < n; ++i) {
    const ComponentSpec& c = t.components[i];
    if (c.kind != K::kMotor || held_by_wall(i)) continue;
    Eigen::Vector3d x = d.position(i), a = d.axis(i).normalized();
    double outer = d.parts[i].s[slot::kRadius] + d_gap + o.wall_mm;
    auto st = FindStrut(body_search, c.id, x, StrutDirections(*shape.exact, x, &a), outer + 0.1);
    if (!st) return MakeError("motor holder of '" + c.id + "': " + st.error().message);
    body_fix.push_back(*st);
  }
  // Axles that turn in place get bearings.
  for (size_t p = 1; p < plan.parts.size(); ++p) {
    const PlannedPart& part = plan.parts[p];
    if (part.shape_part >= 0) continue;
    for (int i : part.components) {
      if (t.components[i].kind != K::kAxle) continue;
      if (TrackSpread(part.motion, AxisPoints(d, i)) > 1e-3) continue;  // carried around, not turning in place
      auto held = hold_shaft(i, true);
      if (!held) return MakeError("axle " + held.error().message);
      body_fix.insert(body_fix.end(), held->fixations.begin(), held->fixations.end());
      if (!held->note.empty()) f.notes.push_back(held->note);
      auto st = lengthen(i, held->extend);
      if (!st) return st.error();
    }
  }
  // Still components fused into the body: pivots and fixed axles at their ends, boards at their rim.
  for (int i : plan.parts[0].components) {
    const ComponentSpec& c = t.components[i];
    if (held_by_wall(i)) {
      Fixation w;
      w.owner = c.id, w.kind = "wall", w.anchor = d.position(i);
      body_fix.push_back(w);
      continue;
    }
    if (c.kind == K::kPin || c.kind == K::kAxle) {
      auto held = hold_shaft(i, false);
      if (!held) return MakeError(std::string(c.kind == K::kPin ? "pin " : "axle ") + held.error().message);
      body_fix.insert(body_fix.end(), held->fixations.begin(), held->fixations.end());
      if (!held->note.empty()) f.notes.push_back(held->note);
      auto st = lengthen(i, held->extend);
      if (!st) return st.error();
      continue;
    }
    Eigen::Vector3d x = d.position(i), a = d.axis(i).normalized();
    double r, half_length;
    ProxyDimensions(c.kind, d.parts[i].s, &r, &half_length);
    auto dirs = c.kind == K::kSplitBoard ? StrutDirections(*shape.exact, x, &a) : StrutDirections(*shape.exact, x, nullptr);
    auto st = FindStrut(body_search, c.id, x, dirs, (c.kind == K::kSplitBoard ? r : std::hypot(r, half_length)) + 0.1);
    if (!st) return MakeError(st.error().message);
    body_fix.push_back(*st);
  }
  timer.Done("place the fixations");

  // The fixations of the body first (the parts of the shape add theirs after them).
  f.fixations = body_fix;
  // Joint bores, per part, in its own frame.
  auto joint_cuts = [&](size_t p, double voxel, FabGrid* grid) -> Status {
    for (const auto& j : plan.joints) {
      if (j.part != static_cast<int>(p)) continue;
      const MotionTrack& shaft = plan.part_of[j.shaft] >= 0 ? plan.parts[plan.part_of[j.shaft]].motion : tracks.components[j.shaft];
      MotionTrack rel = Relative(plan.parts[p].motion, shaft);
      double r, half;
      ProxyDimensions(t.components[j.shaft].kind, d.parts[j.shaft].s, &r, &half);
      // The shaft's bore runs its whole length as printed (lengthened to be held, it reaches on
      // through what turns on it) and a little past (a bore through the mount).
      const Eigen::Vector3d axis = d.axis(j.shaft).normalized();
      const auto& [longer_minus, longer_plus] = printed_longer[j.shaft];
      const Eigen::Vector3d centre = d.position(j.shaft) + 0.5 * (longer_plus - longer_minus) * axis;
      half += 0.5 * (longer_minus + longer_plus);
      std::vector<Primitive> bore;
      if (t.components[j.shaft].kind == K::kRod)
        bore.push_back(Primitive::Cylinder(centre, axis, r, half));
      else
        bore.push_back(Primitive::Cylinder(centre, axis, r, half + 2 * voxel));
      SweepPlan sp = PlanSweep(rel, ShapeOf(bore), tol);
      double g = j.clearance > 0 ? j.clearance + 0.5 * voxel : j.clearance;
      auto cut = SweepPrimitives(bore, sp, g, voxel, progress, "bore " + t.components[j.shaft].id);
      if (!cut) return cut.error();
      grid->Subtract(std::move(*cut));
    }
    return Ok{};
  };

  // 9. The body, built beside the moving parts: ((O u G_fix) \ G_cut) u its still components,
  // less the bores of its joints. It reads the body's cutaways only, which no moving part reads.
  PrintedPart body_part;
  auto build_body = [&]() -> Status {
    std::vector<Primitive> fix_solids;
    for (const auto& fx : body_fix) fix_solids.insert(fix_solids.end(), fx.solids.begin(), fx.solids.end());
    // A coarse sweep that reaches a fixation (an axle in its bearing) cuts it: swept again finely.
    for (int k : body_cut_index) {
      CutawayRecord& rec = f.cutaways[k];
      if (rec.is_subtracted) continue;
      Box3 b = rec.grid.Bounds();
      bool touches = false;
      for (const auto& fs : fix_solids) {
        Box3 fb = fs.Bounds();
        touches = touches || ((b.min.array() <= fb.max.array()).all() && (b.max.array() >= fb.min.array()).all());
      }
      if (!touches) continue;
      int i = t.IndexOf(rec.owner);
      SweepPlan sp = PlanSweep(motion_of(i), ShapeOf(envelopes[i]), tol);
      auto g = SweepPrimitives(envelopes[i], sp, grow, h, progress, "cutaway " + rec.owner);
      if (!g) return g.error();
      rec.grid = std::move(*g), rec.poses = sp.poses.size(), rec.chord_bound_mm = sp.max_grow, rec.is_subtracted = true;
    }
    FabGrid body = f.shell.shell.Copy();
    if (!fix_solids.empty()) {
      auto fix = FabGrid::FromPrimitives(fix_solids, h, progress, "fixations");
      if (!fix) return fix.error();
      FabGrid inside = f.shell.shape.Copy();
      fix->Intersect(std::move(inside));
      f.fixation_grid = fix->Copy();
      body.Union(std::move(*fix));
    }
    for (int k : body_cut_index) {
      if (!f.cutaways[k].is_subtracted) continue;
      FabGrid cut = f.cutaways[k].grid.Copy();
      f.cutaways[k].removed_mm3 = RemovedVolume(cut, body);
      body.Subtract(std::move(cut));
    }
    if (!openings.empty()) {
      auto g = FabGrid::FromPrimitives(openings, h, progress, "openings");
      if (!g) return g.error();
      body.Subtract(std::move(*g));
    }

    {
      PrintedPart bp;
      bp.name = "body", bp.is_body = true, bp.voxel_mm = h, bp.motion = plan.parts[0].motion;
      bp.components = plan.parts[0].components;
      for (int i : plan.parts[0].components) {
        auto g = SolidGrid(component_solids[i], h, progress, t.components[i].id);
        if (!g) return g.error();
        body.Union(std::move(*g));
      }
      auto st = joint_cuts(0, h, &body);
      if (!st) return st.error();
      body.Normalize();
      bp.grid = std::move(body);
      bp.check_motion = bp.motion;
      body_part = std::move(bp);
    }
    return Ok{};
  };

  // 10. The moving parts. Parts of the shape first, one after the other (their struts join the
  // list of fixations in order); then the body and the parts made of components, side by side.
  std::vector<PrintedPart> moving(plan.parts.size());
  std::vector<Status> built(plan.parts.size(), Ok{});
  std::atomic<size_t> parts_done{0};
  auto build_part = [&](size_t p) -> Status {
    const PlannedPart& part = plan.parts[p];
    PrintedPart pp;
    pp.name = part.name, pp.components = part.components, pp.shape_part = part.shape_part, pp.motion = part.motion;
    if (part.shape_part >= 0) pp.check_motion = check_tracks.shape_parts[part.shape_part];
    else pp.check_motion = check_tracks.components[part.carrier];
    bool has_bore = std::any_of(plan.joints.begin(), plan.joints.end(), [&](const JointCut& j) { return j.part == static_cast<int>(p); });
    double voxel = part.shape_part >= 0 ? h : PartVoxel(t, d, part.components, solids, has_bore, h, d_gap);
    pp.voxel_mm = voxel;
    FabGrid grid = FabGrid::Empty(voxel);
    if (part.shape_part >= 0) {
      // Its shell: O on the inner side of its planes, with struts to its handles, less what moves
      // past it.
      const Region& region = regions[p];
      FabGrid side = FabGrid::FromFunction([&](const Eigen::Vector3d& x) { return region.Planes(x); }, shape_box, h);
      FabGrid limb = f.shell.shell.Copy();
      limb.Intersect(std::move(side));
      StrutSearch search = body_search;
      search.obstacles.clear();
      for (int k : part_cuts[p]) search.obstacles.push_back(ObstacleOfGrid(f.cutaways[k].owner, f.cutaways[k].grid, strut_reach));
      const ShapePart& sp = seg->parts[part.shape_part];
      search.may_end_at = [&](const Eigen::Vector3d& x) { return region.Planes(x) < -h; };
      std::vector<Primitive> struts;
      for (int handle : sp.handles) {
        Eigen::Vector3d x = d.position(handle);
        if (held_by_wall(handle)) continue;
        auto st = FindStrut(search, t.components[handle].id, x, StrutDirections(*shape.exact, x, nullptr),
                            d.parts[handle].s[slot::kRadius] + 0.1);
        if (!st) return MakeError("part '" + part.name + "': " + st.error().message);
        struts.insert(struts.end(), st->solids.begin(), st->solids.end());
        f.fixations.push_back(*st);
      }
      if (!struts.empty()) {
        auto g = FabGrid::FromPrimitives(struts, h, progress, "fixations of " + part.name);
        if (!g) return g.error();
        FabGrid inside = f.shell.shape.Copy();
        g->Intersect(std::move(inside));
        FabGrid side2 = FabGrid::FromFunction([&](const Eigen::Vector3d& x) { return region.Planes(x); }, shape_box, h);
        g->Intersect(std::move(side2));
        limb.Union(std::move(*g));
      }
      for (int k : part_cuts[p]) {
        FabGrid cut = f.cutaways[k].grid.Copy();
        f.cutaways[k].removed_mm3 = RemovedVolume(cut, limb);
        limb.Subtract(std::move(cut));
      }
      grid.Union(std::move(limb));
    }
    for (int i : part.components) {
      auto g = SolidGrid(component_solids[i], voxel, progress, t.components[i].id);
      if (!g) return g.error();
      grid.Union(std::move(*g));
    }
    auto st = joint_cuts(p, voxel, &grid);
    if (!st) return st.error();
    grid.Normalize();
    pp.grid = std::move(grid);
    moving[p] = std::move(pp);
    if (!progress.Update("parts", double(++parts_done) / plan.parts.size())) return Progress::CancelledError();
    return Ok{};
  };
  for (size_t p = 1; p < plan.parts.size(); ++p)
    if (plan.parts[p].shape_part >= 0) {
      auto st = build_part(p);
      if (!st) return st.error();
    }
  ParallelFor(plan.parts.size(), [&](size_t p) {
    if (progress.cancelled()) return;
    if (p == 0) built[p] = build_body();
    else if (plan.parts[p].shape_part < 0) built[p] = build_part(p);
  });
  if (!built[0]) return built[0].error();
  f.parts.push_back(std::move(body_part));
  for (size_t p = 1; p < plan.parts.size(); ++p) {
    if (!built[p]) return built[p].error();
    f.parts.push_back(std::move(moving[p]));
  }
  if (progress.cancelled()) return Progress::CancelledError();
  timer.Done("build the parts");

  // A body split by a plane (FABRICATION.md 5.7), for printers that cannot print an assembly in
  // place: the lower half, and the upper half d_gap above the plane; alignment pins stand on the
  // lower half's face where the wall is thick enough, in holes of the upper one.
  if (o.split) {
    Eigen::Vector3d pt = o.split->point, nrm = o.split->normal.normalized();
    FabGrid& body_grid = f.parts[0].grid;
    Box3 bb = body_grid.Bounds();
    bb.Extend(bb.min - Eigen::Vector3d::Constant(2)), bb.Extend(bb.max + Eigen::Vector3d::Constant(2));
    double pin_r = std::max(0.8, 0.5 * o.strut_mm), pin_up = 3.0, pin_down = 1.0, wall = 0.6;
    // Where pins fit: points of the plane deep enough in the body, spread out (farthest first).
    std::vector<Eigen::Vector3d> spots;
    {
      FabGrid::Sampler at(body_grid);
      Eigen::Vector3d u = nrm.unitOrthogonal(), v = nrm.cross(u);
      std::vector<Eigen::Vector3d> candidates;
      double reach = 0.5 * bb.size().norm();
      for (double a = -reach; a <= reach; a += 1.0)
        for (double b = -reach; b <= reach; b += 1.0) {
          Eigen::Vector3d q = pt + (bb.center() - pt - (bb.center() - pt).dot(nrm) * nrm) + a * u + b * v;
          bool deep = true;
          for (double along : {-pin_down, 0.0, 0.5 * pin_up, pin_up + d_gap})
            deep = deep && at(q + along * nrm) < -(pin_r + d_gap + wall);
          if (deep) candidates.push_back(q);
        }
      while (spots.size() < 3 && !candidates.empty()) {
        size_t best = 0;
        double best_d = -1;
        for (size_t k = 0; k < candidates.size(); ++k) {
          double dmin = 1e300;
          for (const auto& q : spots) dmin = std::min(dmin, (q - candidates[k]).norm());
          if (spots.empty()) dmin = (candidates[k] - bb.center()).norm();
          if (dmin > best_d) best_d = dmin, best = k;
        }
        if (!spots.empty() && best_d < 4 * pin_r) break;
        spots.push_back(candidates[best]);
      }
    }
    auto side = [&](double offset, bool upper) {
      return FabGrid::FromFunction([=](const Eigen::Vector3d& x) {
        double above = (x - pt).dot(nrm);
        return upper ? offset - above : above;
      }, bb, h);
    };
    FabGrid upper = body_grid.Copy();
    upper.Intersect(side(d_gap, true));
    body_grid.Intersect(side(0, false));
    if (!spots.empty()) {
      std::vector<Primitive> pins, holes;
      for (const auto& q : spots) {
        pins.push_back(Primitive::Cylinder(q + 0.5 * (pin_up - pin_down) * nrm, nrm, pin_r, 0.5 * (pin_up + pin_down)));
        Primitive hole = Primitive::Cylinder(q + 0.5 * (pin_up + d_gap) * nrm, nrm, pin_r, 0.5 * (pin_up + d_gap) + d_gap);
        hole.grow = d_gap;
        holes.push_back(hole);
      }
      auto pg = FabGrid::FromPrimitives(pins, h, progress, "alignment pins");
      auto hg = FabGrid::FromPrimitives(holes, h, progress, "alignment holes");
      if (!pg) return pg.error();
      if (!hg) return hg.error();
      body_grid.Union(std::move(*pg));
      upper.Subtract(std::move(*hg));
      f.notes.push_back("the body is split by the plane through (" + std::to_string(pt.x()) + ", " + std::to_string(pt.y()) + ", " +
                        std::to_string(pt.z()) + "), with " + std::to_string(spots.size()) + " alignment pins");
    } else {
      f.warnings.push_back("the body's walls at the split plane are too thin for alignment pins: the halves align by their outline");
    }
    body_grid.Normalize();
    upper.Normalize();
    f.parts[0].name = "body_lower";
    PrintedPart up;
    up.name = "body_upper", up.is_body = true, up.voxel_mm = h, up.motion = f.parts[0].motion, up.check_motion = f.parts[0].check_motion;
    up.grid = std::move(upper);
    f.parts.push_back(std::move(up));
  }

  for (auto& part : f.parts)
    for (int i : part.components) part.component_ids.push_back(t.components[i].id);

  // Pairs in contact by design.
  for (const auto& c : t.connections)
    if (const ConnectionRule* rule = RuleOf(t, c); rule && IsGearMesh(*rule)) {
      int pa = plan.part_of[c.a], pb = plan.part_of[c.b];
      if (pa >= 0 && pb >= 0 && pa != pb) f.meshing.push_back({std::min(pa, pb), std::max(pa, pb)});
    }
  for (const auto& j : plan.joints) {
    int ps = plan.part_of[j.shaft];
    if (j.clearance < 0 && ps >= 0 && ps != j.part) f.pressed.push_back({std::min(ps, j.part), std::max(ps, j.part)});
  }

  // 11. Meshes. Cutaways can leave crumbs of shell with nothing to hold them (between two wheel
  // arches, say, or the skin over a wheel that sits against the side): they are dropped
  // (IsLooseCrumb), and said so; anything else apart from the main piece stays, for the check to report.
  // The parts are meshed side by side (the body, the largest, first).
  std::vector<Status> meshed(f.parts.size(), Ok{});
  std::vector<std::string> crumb_notes(f.parts.size());
  auto mesh_part = [&](size_t p) {
    // (Dropping whole pieces below cannot make faces cross: a count of 0 stays true.)
    auto m = f.parts[p].grid.ToMesh(o.adaptivity, progress, "mesh " + f.parts[p].name, &f.parts[p].self_intersections);
    if (!m) {
      meshed[p] = m.error();
      return;
    }
    std::vector<Mesh> pieces = SplitPieces(*m);
    if (pieces.size() > 1) {
      std::vector<Box3> holds;
      for (int i : f.parts[p].components)
        for (const auto& e : envelopes[i]) holds.push_back(e.Bounds());
      if (f.parts[p].is_body)
        for (const auto& fx : f.fixations)
          for (const auto& sol : fx.solids) holds.push_back(sol.Bounds());
      std::vector<double> volumes;
      for (const auto& piece : pieces) volumes.push_back(SignedVolume(piece));
      const double largest = *std::max_element(volumes.begin(), volumes.end());
      Mesh kept;
      int dropped = 0;
      double dropped_volume = 0;
      for (size_t k = 0; k < pieces.size(); ++k) {
        const Mesh& piece = pieces[k];
        const double v = volumes[k];
        Box3 b = BoundingBox(piece);
        bool holds_something = false;
        for (const auto& hb : holds)
          if (!hb.empty() && (b.min.array() <= hb.max.array()).all() && (b.max.array() >= hb.min.array()).all()) holds_something = true;
        if (IsLooseCrumb(piece, v, largest, holds_something, o.min_wall_mm)) {
          ++dropped, dropped_volume += v;
          continue;
        }
        AppendMesh(piece, &kept);
      }
      if (dropped > 0) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "part '%s': %d loose crumbs of %.1f mm^3 in all, left by its cutaways, were dropped",
                      f.parts[p].name.c_str(), dropped, dropped_volume);
        crumb_notes[p] = buf;
      }
      *m = std::move(kept);
    }
    f.parts[p].mesh = std::move(*m);
  };
  ParallelFor(f.parts.size(), mesh_part);
  for (size_t p = 0; p < f.parts.size(); ++p) {
    if (!meshed[p]) return meshed[p].error();
    if (!crumb_notes[p].empty()) f.notes.push_back(crumb_notes[p]);
  }
  timer.Done("mesh the parts");
  return f;
}

}  // namespace cogform
