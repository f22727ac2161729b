#include "session/session.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "constraints/expand_template.h"
#include "geometry/shape_edit.h"
#include "geometry/surface_samples.h"
#include "io/design_reader.h"
#include "io/segmentation_json.h"
#include "io/shape_file.h"
#include "io/template_json.h"
#include "util/text_format.h"

namespace cogform {
namespace {

Box3 InsideBox(const MechanismTemplate& t, bool inside_only) {
  Box3 box;
  for (const auto& c : t.components) {
    if (c.kind == ComponentKind::kGroundPlane || (inside_only && !c.is_inside)) continue;
    double r, h;
    ProxyDimensions(c.kind, c.scalars.data(), &r, &h);
    double reach = std::sqrt(r * r + h * h);
    box.Extend(c.position + Eigen::Vector3d::Constant(reach));
    box.Extend(c.position - Eigen::Vector3d::Constant(reach));
  }
  return box;
}

std::string Mm(double v) { return Printf("%.0f", v); }

}  // namespace

Result<Eigen::Vector3d> ParseOffset(const std::string& text) {
  double x, y, z;
  char rest;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf%c", &x, &y, &z, &rest) != 3 || !std::isfinite(x + y + z))
    return MakeError("--offset takes X,Y,Z in mm, not '" + text + "'");
  return Eigen::Vector3d(x, y, z);
}

// A design's coordinates are in the frame of the shape as it was placed: refuse to continue it
// in a shape placed differently (another --shape-size, --shape-up or mesh).
Status CheckShapePlacement(const std::string& design_path, const LoadedDesign& d, const TargetShape& shape) {
  if (!d.has_placement) return Ok{};
  bool differs = std::abs(d.scale - shape.scale) > 1e-9 * std::max(1.0, d.scale) ||
                 (d.translation - shape.translation).norm() > 1e-6 ||
                 (d.rotation - shape.rotation).cwiseAbs().maxCoeff() > 1e-9;
  if (differs)
    return MakeError(design_path + ": the design was made with the shape placed differently (scale " +
                     std::to_string(d.scale) + ", now " + std::to_string(shape.scale) +
                     "): use the same mesh and --shape-size / --shape-up / --shape-yaw");
  return Ok{};
}

Eigen::Vector3d MechanismExtent(const MechanismTemplate& t) { return InsideBox(t, false).size(); }

Result<std::unique_ptr<Session>> Session::Open(const std::string& template_path, const std::string& shape_path,
                                               const SessionOptions& options) {
  auto t = LoadTemplate(template_path);
  if (!t) return t.error();
  return Open(std::move(*t), shape_path, options);
}

Result<std::unique_ptr<Session>> Session::Open(MechanismTemplate t, const std::string& shape_path,
                                               const SessionOptions& options) {
  std::unique_ptr<Session> s(new Session);
  s->options_ = options;
  s->template_ = std::make_unique<MechanismTemplate>(std::move(t));
  MechanismTemplate& mech = *s->template_;
  // The design to continue, read once (it names every value of every component, so reading it
  // before the template is placed gives the same design as after).
  std::optional<LoadedDesign> loaded;
  if (!options.design_path.empty()) {
    auto read = LoadDesign(options.design_path, mech);
    if (!read) return read.error();
    loaded = std::move(*read);
  }
  // An automatic up axis with a design to continue: the axis the design was made with (the one
  // its placement turns to +Z), whichever the shape's proportions would pick.
  ShapeOptions shape_options = options.shape;
  std::string design_up;
  if (shape_options.up == 'a' && loaded && loaded->has_placement)
    for (int k = 0; k < 3; ++k)
      if (loaded->rotation(2, k) > 0.5) shape_options.up = "xyz"[k], design_up = std::string(1, "xyz"[k]);
  auto shape = LoadTargetShape(shape_path, shape_options, MechanismExtent(mech));
  if (!shape) return shape.error();
  if (!design_up.empty()) (*shape)->up_why = "the file's " + design_up + " axis is put up, as in " + options.design_path;
  s->shape_ = std::move(*shape);
  s->loaded_mesh_ = s->shape_->mesh;
  s->loaded_grid_ = *s->shape_->grid;
  if (!s->shape_->repairs.empty()) s->warnings_.push_back(shape_path + ": repaired: " + s->shape_->repairs);
  // Bounds given as shares of the shape are sized by the shape as loaded (a shape edit keeps them).
  auto resolved = ResolveShapeBounds(&mech, BoundingBox(s->shape_->mesh).size());
  if (!resolved) return resolved.error();

  // Initial placement: the ground plane at the shape's lowest point (z = 0 after normalising),
  // the mechanism centred in the shape's footprint, then the user's offset.
  Box3 all = InsideBox(mech, false);
  Eigen::Vector3d shift(-all.center().x(), -all.center().y(), 0);
  int ground = mech.ground();
  if (ground >= 0) shift.z() = -mech.components[ground].position.z();
  if (options.has_offset) shift += options.offset;
  for (auto& c : mech.components)
    if (c.kind != ComponentKind::kGroundPlane) c.position += shift;
  if (ground >= 0) mech.components[ground].position.z() = 0;

  Box3 inside = InsideBox(mech, true), body = BoundingBox(s->shape_->mesh);
  if (!inside.empty()) {
    Eigen::Vector3d need = inside.size(), have = body.size();
    if ((need.array() > have.array()).any())
      s->warnings_.push_back("the template's inside parts span " + Mm(need.x()) + " x " + Mm(need.y()) + " x " +
                             Mm(need.z()) + " mm but the shape is " + Mm(have.x()) + " x " + Mm(have.y()) + " x " +
                             Mm(have.z()) + " mm: it cannot fit; check the unit (--shape-size MM) and the up axis (--shape-up)");
  }

  Design design = Design::FromTemplate(mech);
  std::vector<FixedScalar> fixed;
  if (loaded) {
    auto same = CheckShapePlacement(options.design_path, *loaded, *s->shape_);
    if (!same) return same.error();
    design = loaded->design;
    fixed = loaded->fixed;
  }
  if (!options.segmentation_path.empty()) {
    auto seg = LoadSegmentation(options.segmentation_path, mech, *s->shape_);
    if (!seg) return seg.error();
    s->segmentation_ = std::move(*seg);
  }
  auto solver = MechanismSolver::Create(mech, design, s->shape_->grid.get(), options.solver, s->segmentation());
  if (!solver) return solver.error();
  s->solver_ = std::move(*solver);
  // All together: scalars a constraint ties (the modules of meshing gears) cannot move one at a time.
  if (!fixed.empty()) {
    StepReport r = s->solver_->SetScalars(fixed, true);
    if (!r.accepted()) {
      std::string which;
      for (const auto& f : fixed)
        which += (which.empty() ? "" : ", ") + mech.components[f.component].id + "'s " + KindInfo(mech.components[f.component].kind).scalars[f.slot];
      return MakeError(options.design_path + ": the fixed parameters (" + which + ") cannot be held: " + r.message +
                       (r.violated.empty() ? "" : " (" + Describe(r.violated, 2) + ")"));
    }
  }
  // The template's own state must satisfy the hard constraints; repair it by projection if not.
  auto repaired = s->RepairOrRefuse("the template's initial state");
  if (!repaired) return MakeError(mech.source + ": " + repaired.error().message);
  if (*repaired > 0) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "the template's initial state violated hard constraints by up to %.3g; repaired by projection", *repaired);
    s->warnings_.push_back(mech.source + ": " + buf);
  }
  s->initial_ = s->solver_->design();
  return s;
}

Status Session::Reset(const Design& design) {
  auto replaced = ReplaceSolver(design);
  if (!replaced) return replaced.error();
  return Ok{};
}

Result<Session::Replaced> Session::ReplaceSolver(const Design& design) {
  auto solver = MakeSolver(*shape_, design, {});
  if (!solver) return solver.error();
  Replaced old{std::move(solver_), std::move(log_)};
  solver_ = std::move(*solver);
  log_.clear();
  return old;
}


Result<std::unique_ptr<MechanismSolver>> Session::MakeSolver(const TargetShape& shape, const Design& design,
                                                            const std::vector<FixedScalar>& fixed) const {
  Design held = design;
  for (const auto& f : fixed) held.parts[f.component].s[f.slot] = f.value;
  auto solver = MechanismSolver::Create(*template_, held, shape.grid.get(), solver_->options(), segmentation());
  if (!solver) return solver.error();
  for (const auto& f : fixed) (*solver)->HoldScalar(f.component, f.slot);
  return solver;
}

Result<std::unique_ptr<TargetShape>> Session::WarpedShape(const ShapeEdit& edit, bool* exact) const {
  auto maps = ShapeEditMaps(BoundingBox(loaded_mesh_), edit);
  if (!maps) return maps.error();
  *exact = SdfGrid::WarpIsExact(*maps);
  return WarpTarget(*shape_, MapMesh(loaded_mesh_, *maps), loaded_grid_, *maps);
}

void Session::BuildShapeFieldOnTheSide(bool exact, bool resolve) {
  // A build for an earlier edit is of no use now; its thread ends at OpenVDB's next stage.
  if (pending_field_) pending_field_->Cancel(), cancelled_fields_.push_back(std::move(pending_field_));
  cancelled_fields_.erase(std::remove_if(cancelled_fields_.begin(), cancelled_fields_.end(),
                                         [](const auto& f) { return f->ready(); }),
                          cancelled_fields_.end());
  if (exact) return;
  // An edited shape is not kept in the store: an editor's slider makes a new mesh every step,
  // each of which would write a field of megabytes that nothing reads again.
  SdfGridOptions options = options_.shape.grid;
  options.store = nullptr;
  pending_field_ = std::make_unique<BackgroundShapeField>(shape_->mesh, options);
  pending_resolves_ = resolve;
}

Status Session::EditShape(const ShapeEdit& edit, bool build_own_field) {
  const auto start = std::chrono::steady_clock::now();
  if (edit == shape_edit_) {
    // The end of a preview: the edit is in place, its own field is still to be built.
    auto maps = ShapeEditMaps(BoundingBox(loaded_mesh_), edit);
    if (build_own_field && !pending_field_ && shape_->grid->is_warped() && maps && !SdfGrid::WarpIsExact(*maps)) {
      BuildShapeFieldOnTheSide(false, true);
      pending_since_ = start;
    }
    return Ok{};
  }
  bool exact = false;
  auto shape = WarpedShape(edit, &exact);
  if (!shape) return shape.error();
  auto solver = MakeSolver(**shape, design(), solver_->fixed_scalars());
  if (!solver) return solver.error();
  // The old solver points into the old grid: swap both together.
  solver_ = std::move(*solver);
  shape_ = std::move(*shape);
  shape_edit_ = edit;
  StepReport r = solver_->SolveFully();
  // The step's time is the edit's: the edited mesh, its Embree scene and warped field, and the
  // solve. The edited mesh's own field is started after it, so it does not share the cores.
  r.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  Record("edit shape", r);
  // A preview cancels the build of the edit before it and starts none.
  BuildShapeFieldOnTheSide(exact || !build_own_field, true);
  pending_since_ = start;
  return Ok{};
}

ShapeRefinement Session::RefineShape(bool wait) {
  if (!pending_field_ || (!wait && !pending_field_->ready())) return ShapeRefinement::kNothing;
  std::unique_ptr<BackgroundShapeField> pending = std::move(pending_field_);
  auto field = pending->Take();
  if (!field) {
    warnings_.push_back("the edited shape's own distance field could not be built (" + field.error().message +
                        "); the mechanism is kept inside by the loaded shape's field read through the edit, which "
                        "leaves it less room but never too much");
    return ShapeRefinement::kNotBuilt;
  }
  auto own = std::make_unique<SdfGrid>(std::move(field->grid));
  // The solver points into the warped field: it stays alive in `own` until the solver is replaced.
  std::swap(shape_->grid, own);
  auto solver = MakeSolver(*shape_, design(), solver_->fixed_scalars());
  if (!solver) {
    std::swap(shape_->grid, own);
    warnings_.push_back("the edited shape's own distance field was not taken: " + solver.error().message);
    return ShapeRefinement::kNotBuilt;
  }
  solver_ = std::move(*solver);
  // The exact queries on the tree built for them (the edit's own was built for speed; both
  // answer the same).
  shape_->exact = std::move(field->exact);
  if (!pending_resolves_) return ShapeRefinement::kTaken;
  StepReport r = solver_->SolveFully();
  r.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - pending_since_).count();
  Record("exact shape field", r);
  return ShapeRefinement::kReSolved;
}

Status Session::SetFabrication(const FabricationParameters& f) {
  if (auto problem = CheckFabrication(f)) return MakeError(problem->name + " " + problem->why);
  FabricationParameters before = template_->fabrication;
  Design start = design();
  std::vector<FixedScalar> fixed = solver_->fixed_scalars();
  template_->fabrication = f;
  auto solver = MakeSolver(*shape_, start, fixed);
  if (!solver) {
    template_->fabrication = before;
    return solver.error();
  }
  StepReport projected = (*solver)->Project();
  if (!projected.accepted()) {
    template_->fabrication = before;
    std::string names = Describe(projected.violated, 3);
    return MakeError("no valid mechanism with these fabrication parameters (" + names + "); kept the previous ones");
  }
  solver_ = std::move(*solver);
  Record("fabrication", solver_->SolveFully());
  return Ok{};
}

SessionState Session::Snapshot() const {
  return {design(), solver_->fixed_scalars(), template_->fabrication, shape_edit_};
}

Status Session::RestoreSnapshot(const SessionState& state) {
  if (state.design.parts.size() != template_->components.size())
    return MakeError("the saved state has " + std::to_string(state.design.parts.size()) + " components, the template " +
                     std::to_string(template_->components.size()));
  std::unique_ptr<TargetShape> shape;
  bool exact = false;
  if (state.shape_edit != shape_edit_) {
    auto warped = WarpedShape(state.shape_edit, &exact);
    if (!warped) return warped.error();
    shape = std::move(*warped);
  }
  FabricationParameters before = template_->fabrication;
  template_->fabrication = state.fabrication;
  auto solver = MakeSolver(shape ? *shape : *shape_, state.design, state.fixed);
  if (!solver) {
    template_->fabrication = before;
    return solver.error();
  }
  solver_ = std::move(*solver);
  if (shape) {
    shape_ = std::move(shape), shape_edit_ = state.shape_edit;
    BuildShapeFieldOnTheSide(exact, false);
  }
  // A restoration is exact: a field still being built for this shape is taken without a solve.
  pending_resolves_ = false;
  return Ok{};
}

void Session::ExplainRefusal(const ConflictRequest& request, StepReport* r) const {
  ConflictInput in;
  in.mechanism = template_.get();
  in.valid = &solver_->design();
  in.held = solver_->fixed_scalars();
  in.grid = shape_->grid.get();
  in.segmentation = segmentation();
  in.options = solver_->options();
  in.violated = r->violated;
  ConflictExplanation why = ExplainConflict(in, request);
  if (why.members.empty()) return;
  r->conflict = why.members;
  r->message += ": " + why.Sentence();
}

StepReport Session::DragStep(int component, const Eigen::Vector3d& target) {
  StepReport r = solver_->Drag(component, target);
  if (!r.accepted() && component >= 0 && component < static_cast<int>(template_->components.size())) {
    if (explained_drag_ != component) {
      ConflictRequest request;
      request.dragged = component, request.target = target;
      std::string plain = r.message;
      ExplainRefusal(request, &r);
      explained_drag_ = component;
      drag_conflict_ = r.conflict;
      drag_conflict_sentence_ = r.message.substr(plain.size());
    } else {
      r.conflict = drag_conflict_;
      r.message += drag_conflict_sentence_;
    }
  }
  Record("drag " + template_->components[component].id, r);
  return r;
}

StepReport Session::Release(int component) {
  explained_drag_ = -1;
  StepReport r = solver_->Release(component);
  Record("release " + template_->components[component].id, r);
  return r;
}

void Session::PlaceWithoutSolving(int component, const Eigen::Vector3d& target) { solver_->SetUserTarget(component, target); }

Result<double> Session::RepairOrRefuse(const std::string& what) {
  // Named before the projection: what the state itself gets wrong (after a failed projection
  // everything is off).
  std::vector<Violation> wrong;
  double before = solver_->MaxHardResidual(&wrong);
  if (before <= solver_->options().hard_tolerance_mm) return 0.0;
  StepReport r = solver_->Project();
  Record("repair " + what, r);
  if (!r.accepted()) return MakeError(what + " violates hard constraints that a projection cannot repair: " + Describe(wrong, 5));
  return before;
}

StepReport Session::SolveFully(const std::string& action) {
  StepReport r = solver_->SolveFully();
  Record(action, r);
  return r;
}

Status Session::Apply(const Edit& edit) {
  int n = static_cast<int>(template_->components.size());
  bool whole_design = edit.kind == Edit::Kind::kSolve || edit.kind == Edit::Kind::kRoundTeeth || edit.kind == Edit::Kind::kShape;
  if (!whole_design && (edit.component < 0 || edit.component >= n))
    return MakeError(edit.json_path + ": the edit names no component of the template");
  const std::string id = whole_design ? "" : template_->components[edit.component].id;
  switch (edit.kind) {
    case Edit::Kind::kDrag: {
      const Eigen::Vector3d start = design().position(edit.component);
      for (size_t k = 0; k < edit.path.size(); ++k) DragStep(edit.component, edit.Target(k, start));
      if (edit.release) Release(edit.component);
      return Ok{};
    }
    case Edit::Kind::kRemoveUserConstraint: {
      auto s = solver_->RemoveUserConstraint(edit.component);
      if (!s) return MakeError(edit.json_path + ": " + s.error().message);
      Record("remove user constraint " + id, solver_->SolveFully());
      return Ok{};
    }
    case Edit::Kind::kSet: {
      // A refused set is an error, not a quiet line in the log: the state stays as it was.
      const std::string what = id + "." + KindInfo(template_->components[edit.component].kind).scalars[edit.slot];
      StepReport r = solver_->SetScalar(edit.component, edit.slot, edit.value, edit.keep_fixed);
      if (!r.accepted() && !IsRefusedBeforeSolving(r.outcome)) {
        ConflictRequest request;
        request.values = {{edit.component, edit.slot, edit.value}};
        request.keep_fixed = edit.keep_fixed;
        ExplainRefusal(request, &r);
      }
      Record("set " + what, r);
      if (!r.accepted()) {
        char value[32];
        std::snprintf(value, sizeof value, "%g", edit.value);
        return MakeError((edit.json_path.empty() ? "" : edit.json_path + ": ") + what + " cannot be set to " + value +
                         ": " + r.message);
      }
      return Ok{};
    }
    case Edit::Kind::kRoundTeeth:
      RoundTeeth();
      return Ok{};
    case Edit::Kind::kPriority:
      solver_->SetUserPriority(edit.component, edit.value);
      Record("priority " + id, solver_->SolveFully());
      return Ok{};
    case Edit::Kind::kSolve:
      SolveFully("solve");
      return Ok{};
    case Edit::Kind::kShape: {
      auto edited = EditShape(edit.shape);
      if (!edited) return MakeError((edit.json_path.empty() ? "" : edit.json_path + ": ") + edited.error().message);
      // A script's next step meets the same shape whatever the machine's speed.
      RefineShape(true);
      return Ok{};
    }
  }
  return Ok{};
}

Status Session::ApplyAll(const std::vector<Edit>& edits) {
  for (const auto& e : edits) {
    auto s = Apply(e);
    if (!s) return s;
  }
  return Ok{};
}

ContainmentCheck Session::VerifyContainment() const { return CheckContainment(*template_, *shape_, design()); }
ContainmentCheck Session::VerifyOutside() const { return CheckOutside(*template_, *shape_, design()); }

std::vector<std::pair<std::string, double>> Session::WheelSpeeds() const {
  std::vector<std::pair<std::string, double>> out;
  const Design& d = design();
  for (const auto& f : template_->functionals) {
    if (f.type != FunctionalType::kEqualLinearSpeed) continue;
    for (int w : f.parts) {
      auto train = FindGearTrain(*template_, f.driver, w);
      if (!train) continue;
      double v = d.parts[w].s[slot::kRadius];
      for (auto [g1, g2] : *train) v *= d.parts[g1].s[slot::kTeeth] / d.parts[g2].s[slot::kTeeth];
      out.push_back({template_->components[w].id, v});
    }
  }
  return out;
}

}  // namespace cogform
