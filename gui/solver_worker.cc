#include "gui/solver_worker.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <optional>

#include "fabrication/assembly.h"
#include "fabrication/fab_check.h"
#include "fabrication/fab_export.h"
#include "fabrication/polygon2d.h"
#include "geometry/display_mesh.h"
#include "io/design_json.h"
#include "io/json_util.h"
#include "io/session_file.h"
#include "kinematics/motion_verdict.h"
#include "session/design_report.h"
#include "gui/view_json.h"

namespace cogform::gui {

SolverWorker::SolverWorker(std::function<void()> on_command_done)
    : on_command_done_(std::move(on_command_done)), thread_([this] { Run(); }) {}

SolverWorker::~SolverWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    queue_.clear();
  }
  wake_.notify_all();
  thread_.join();
}

void SolverWorker::Post(Command c) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    // Newest target wins: a drag target that has not started yet is replaced, not queued.
    if (c.kind == Command::Kind::kDragTo && !queue_.empty() && queue_.back().kind == Command::Kind::kDragTo &&
        queue_.back().component == c.component) {
      queue_.back().target = c.target;
    } else if (c.kind == Command::Kind::kShapeEdit && !queue_.empty() && queue_.back().kind == Command::Kind::kShapeEdit &&
               queue_.back().value != 0) {
      queue_.back() = std::move(c);  // a preview not started yet gives way to the newer edit
    } else {
      queue_.push_back(std::move(c));
    }
    view_.is_busy = true;
  }
  wake_.notify_one();
}

WorkerView SolverWorker::View() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return view_;
}

void SolverWorker::WaitIdle() const {
  std::unique_lock<std::mutex> lock(mutex_);
  idle_.wait(lock, [&] { return (AllCommandsRan() && !view_.is_refining_shape) || stop_; });
}

bool SolverWorker::WaitCommandsFor(double seconds) const {
  std::unique_lock<std::mutex> lock(mutex_);
  return idle_.wait_for(lock, std::chrono::duration<double>(seconds), [&] { return AllCommandsRan() || stop_; });
}

std::vector<double> SolverWorker::step_milliseconds() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return step_ms_;
}

void SolverWorker::Run() {
  for (;;) {
    std::optional<Command> next;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      auto woken = [&] { return stop_ || !queue_.empty(); };
      // While an edited shape's own field is built on its thread, look for it every 50 ms.
      // (session_ is only ever touched on this thread.)
      const bool refining = session_ && session_->is_refining_shape();
      if (refining) wake_.wait_for(lock, std::chrono::milliseconds(50), woken);
      else wake_.wait(lock, woken);
      if (stop_) break;
      if (queue_.empty()) {
        running_command_ = true;
        lock.unlock();
        TakeShapeField(false);
        lock.lock();
        running_command_ = false;
        view_.is_refining_shape = session_->is_refining_shape();
        lock.unlock();
        idle_.notify_all();
        continue;
      }
      next = std::move(queue_.front());
      queue_.pop_front();
      running_command_ = true;
    }
    Execute(*next);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      running_command_ = false;
      view_.is_refining_shape = session_ && session_->is_refining_shape();
      view_.is_busy = !queue_.empty();
    }
    if (on_command_done_) on_command_done_();  // before the waiters are woken: they see it done
    idle_.notify_all();
  }
  idle_.notify_all();
}

void SolverWorker::TakeShapeField(bool wait) {
  if (!session_) return;
  switch (session_->RefineShape(wait)) {
    case ShapeRefinement::kNothing: return;
    case ShapeRefinement::kTaken: return Publish("the edited shape's own distance field", nullptr);
    case ShapeRefinement::kReSolved:
      history_.Amend(session_->Snapshot());
      return Publish("the edited shape's own distance field", &session_->log().back().report);
    case ShapeRefinement::kNotBuilt: return Publish("warning: " + session_->warnings().back(), nullptr);
  }
}

void SolverWorker::Fail(const std::string& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  view_.message = message;
  view_.message_is_error = true;
  view_.version++;
}

// The automatic fit from the template's own start, as cogform retarget does without edits; the
// window shows its progress and can cancel it (the best placement so far is kept).
void SolverWorker::Fit() {
  cancel_fit_ = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    view_.is_fitting = true, view_.fit_stage = "starting", view_.fit_fraction = 0;
    view_.version++;
  }
  FitOptions o;
  o.progress = [this](const std::string& stage, double fraction) {
    std::lock_guard<std::mutex> lock(mutex_);
    view_.fit_stage = stage, view_.fit_fraction = fraction;
    view_.version++;
    return !cancel_fit_.load();
  };
  FitReport r = session_->Fit(o);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    view_.is_fitting = false;
    view_.fit_message = r.message;
  }
  PushHistory("fit");
  StepReport last = session_->log().empty() ? StepReport{} : session_->log().back().report;
  Publish("fit: " + r.message, session_->log().empty() ? nullptr : &last);
  std::lock_guard<std::mutex> lock(mutex_);
  view_.message_is_error = !(r.contained && r.whole_teeth);
  view_.version++;
}

// cogform export of the design as it is, with the window kept up to date on its progress; the
// cutaways and fixations come back as meshes for the viewport.
void SolverWorker::Export(const Command& c) {
  cancel_export_ = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    view_.is_exporting = true, view_.export_stage = "starting", view_.export_fraction = 0;
    view_.version++;
  }
  Progress progress([this](const std::string& stage, double fraction) {
    std::lock_guard<std::mutex> lock(mutex_);
    view_.export_stage = stage, view_.export_fraction = fraction;
    view_.version++;
    return !cancel_export_.load();
  });
  auto finish = [this](const std::string& message, bool is_error, std::shared_ptr<const ExportResult> result) {
    std::lock_guard<std::mutex> lock(mutex_);
    view_.is_exporting = false;
    if (result) view_.export_result = result, view_.export_version++;
    view_.message = message, view_.message_is_error = is_error;
    view_.version++;
  };
  FabInput in;
  in.mechanism = &session_->mechanism(), in.design = &session_->design(), in.shape = &session_->shape();
  in.segmentation = session_->segmentation(), in.options = c.fab;
  auto made = Fabricate(in, progress);
  if (!made) {
    if (Progress::Cancelled(made.error())) return finish("export cancelled: " + c.path + " is as it was", false, nullptr);
    return finish("cannot export: " + made.error().message, true, nullptr);
  }
  ExportInfo info;
  info.template_file = session_->mechanism().source, info.template_name = session_->mechanism().name;
  info.shape_file = session_->shape().source, info.design_file = "(the editor's design)";
  auto checked = CheckAndWriteFabrication(*made, c.fab, info, c.path, progress);
  if (!checked) {
    if (Progress::Cancelled(checked.error())) return finish("export cancelled: " + c.path + " is as it was", false, nullptr);
    return finish("cannot export: " + checked.error().message, true, nullptr);
  }
  const FabChecks& checks = *checked;
  auto result = std::make_shared<ExportResult>();
  result->folder = c.path, result->is_ok = checks.is_ok(), result->failures = checks.failures, result->notes = made->notes;
  for (const auto& p : made->parts) result->parts.push_back(p.name);
  Mesh cuts, fixes;
  for (const auto& cut : made->cutaways)
    if (cut.cuts == "body" && cut.is_subtracted) {
      auto m = cut.grid.ToMesh(0.5, Progress(), "cutaway");
      if (m) AppendMesh(*m, &cuts);
    }
  if (made->fixation_grid.active_voxels() > 0) {
    auto m = made->fixation_grid.ToMesh(0.2, Progress(), "fixations");
    if (m) fixes = std::move(*m);
  }
  result->cutaways = std::make_shared<Mesh>(std::move(cuts));
  result->fixations = std::make_shared<Mesh>(std::move(fixes));
  result->summary = std::to_string(made->parts.size()) + " parts written to " + c.path +
                    (checks.is_ok() ? "; every check passed" : "; " + std::to_string(checks.failures.size()) + " check(s) failed");
  finish("exported: " + result->summary, !checks.is_ok(), result);
}

void SolverWorker::PushHistory(const std::string& label) { history_.Push(session_->Snapshot(), label); }

void SolverWorker::Execute(const Command& c) {
  using K = Command::Kind;
  // These may replace the shape; Publish sends the new mesh to the window.
  if (c.kind == K::kOpen || c.kind == K::kOpenSession || c.kind == K::kShapeEdit || c.kind == K::kUndo ||
      c.kind == K::kRedo)
    shape_generation_++;
  if (c.kind == K::kOpen || c.kind == K::kOpenSession) {
    nlohmann::json view;
    auto opened = c.kind == K::kOpen ? Session::Open(c.template_path, c.shape_path, c.options)
                                     : OpenSessionFile(c.path, &view, c.options.shape.grid.store);
    if (!opened) return Fail(opened.error().message);
    session_ = std::move(*opened);
    history_.Reset(session_->Snapshot());
    paused_ = false;
    dragging_ = -1;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      // The template and its design change together: a frame never sees one without the other.
      view_.mechanism = std::make_shared<MechanismTemplate>(session_->mechanism());
      view_.design = session_->design();
      view_.template_path = session_->mechanism().source;
      view_.shape_path = session_->shape().source;
      view_.loaded_camera = CameraOfSessionView(view);
      view_.loaded_view_version++;
    }
    std::string opened_what = c.kind == K::kOpen ? "opened " + c.template_path : "opened session " + c.path;
    for (const auto& w : session_->warnings()) opened_what += "; warning: " + w;
    return Publish(opened_what, nullptr);
  }
  if (!session_) return Fail("open a template and a shape first");
  switch (c.kind) {
    case K::kSaveSession: {
      auto saved = SaveSessionFile(c.path, *session_, SessionViewToJson(c.camera));
      if (!saved) return Fail(saved.error().message);
      return Publish("saved " + c.path, nullptr);
    }
    case K::kWriteReport: {
      nlohmann::json j = DesignToJson(*session_);
      j["gui"] = WindowFiguresToJson(c.figures);
      auto written = WriteFileAtomically(c.path, j.dump(2) + "\n");
      if (!written) return Fail(written.error().message);
      return;
    }
    case K::kDragTo: {
      dragging_ = c.component;
      if (paused_) return;  // the window shows the placement; nothing is solved until resumed
      StepReport r = session_->DragStep(c.component, c.target);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        step_ms_.push_back(r.milliseconds);
      }
      return Publish("drag " + session_->mechanism().components[c.component].id, &r);
    }
    case K::kRelease: {
      dragging_ = -1;
      const std::string& id = session_->mechanism().components[c.component].id;
      if (paused_) {
        session_->PlaceWithoutSolving(c.component, c.target);
        PushHistory("place " + id);
        return Publish("placed " + id + " (optimisation paused)", nullptr);
      }
      StepReport r = session_->Release(c.component);
      PushHistory("drag " + id);
      return Publish("release " + id, &r);
    }
    case K::kEdit: {
      size_t before = session_->log().size();
      auto applied = session_->Apply(c.edit);
      if (!applied) {
        Fail(applied.error().message);
        // A refused set: its conflict is tinted like a refused drag's.
        if (session_->log().size() > before && !session_->log().back().report.accepted()) {
          std::lock_guard<std::mutex> lock(mutex_);
          view_.rejected_by = session_->log().back().report.violated;
          view_.conflict = session_->log().back().report.conflict;
          view_.version++;
        }
        return;
      }
      const StepReport* r = session_->log().size() > before ? &session_->log().back().report : nullptr;
      std::string action = session_->log().size() > before ? session_->log().back().action : "edit";
      PushHistory(action);
      return Publish(action, r);
    }
    case K::kFabrication: {
      auto set = session_->SetFabrication(c.fabrication);
      if (!set) return Fail(set.error().message);
      PushHistory("fabrication parameters");
      return Publish("fabrication parameters", &session_->log().back().report);
    }
    case K::kShapeEdit: {
      const bool preview = c.value != 0;
      auto edited = session_->EditShape(c.shape_edit, !preview);
      if (!edited) return Fail(edited.error().message);
      if (preview) return Publish("edit shape (preview)", session_->log().empty() ? nullptr : &session_->log().back().report);
      PushHistory("edit shape");
      return Publish("edit shape", session_->log().empty() ? nullptr : &session_->log().back().report);
    }
    case K::kPause: {
      bool pause = c.value != 0;
      if (pause == paused_) return;
      paused_ = pause;
      if (pause) return Publish("optimisation paused: drags place user constraints without solving", nullptr);
      StepReport r = session_->SolveFully("solve after pause");
      PushHistory("solve after pause");
      return Publish("optimisation resumed", &r);
    }
    case K::kUndo:
    case K::kRedo: {
      std::string label;
      const SessionState* s = c.kind == K::kUndo ? history_.Undo(&label) : history_.Redo(&label);
      if (!s) return Fail(c.kind == K::kUndo ? "nothing to undo" : "nothing to redo");
      auto restored = session_->RestoreSnapshot(*s);
      if (!restored) return Fail(restored.error().message);
      return Publish((c.kind == K::kUndo ? "undo " : "redo ") + label, nullptr);
    }
    case K::kSimulate: {
      TakeShapeField(true);
      SimulationOptions o;
      if (c.value > 0) o.samples = static_cast<int>(c.value);
      o.segmentation = session_->segmentation();  // its parts ride on their handles, as in the CLI
      Design moved = session_->design();
      auto result = SimulateMechanism(session_->mechanism(), moved, &session_->shape(), o);
      if (!result) return Fail(result.error().message);
      std::string summary = "simulated: worst clearance " + std::to_string(result->worst_clearance_mm).substr(0, 6) +
                            " mm (d_gap " + std::to_string(result->d_gap).substr(0, 4) + ")";
      // The verdict `cogform simulate` gives: a tear, a lock-up, a collision or a part carried out.
      const MotionVerdict verdict = JudgeMotion(*result);
      const bool bad = !verdict.clear();
      if (bad) summary += "; " + verdict.message;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        view_.simulation = std::make_shared<SimulationResult>(std::move(*result));
        view_.simulated_design = std::make_shared<Design>(moved);
        view_.simulation_version++;
        view_.message = summary;
        view_.message_is_error = bad;
        view_.version++;
      }
      return;
    }
    case K::kExport:
      // Printed from the edited shape's own field, not the bound it had meanwhile.
      TakeShapeField(true);
      return Export(c);
    case K::kFit:
      TakeShapeField(true);
      return Fit();
    default:
      return;
  }
}

void SolverWorker::Publish(const std::string& action, const StepReport* report) {
  const MechanismSolver& solver = session_->solver();
  double tol = solver.options().hard_tolerance_mm;
  // Containment by Embree's exact distance after whole edits; drag steps keep the last figures.
  bool is_drag_step = action.rfind("drag ", 0) == 0 && dragging_ >= 0;
  // Every term's residual costs about 1 ms on DRIVETRAIN, 40 % of a drag step: while newer
  // commands wait, a drag step publishes its own max hard residual and keeps the last list.
  bool more_waiting;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    more_waiting = !queue_.empty();
  }
  bool list_terms = !(is_drag_step && more_waiting && report);
  std::vector<TermRow> rows;
  double worst = list_terms ? 0 : report->max_hard_residual;
  auto add_row = [&](const std::string& name, const std::vector<int>& components, bool is_hard, double residual) {
    rows.push_back({name, components, is_hard, is_hard ? residual > tol : residual > 1e-9, residual});
    if (is_hard) worst = std::max(worst, residual);
  };
  // After whole edits, the same report and verdict as the CLI's (session/design_report.h).
  std::optional<DesignReport> whole;
  if (!is_drag_step) {
    whole = MakeDesignReport(*session_);
    for (const auto& t : whole->terms) add_row(t.name, t.components, t.is_hard, t.residual);
  } else if (list_terms) {
    for (const auto& v : solver.Evaluate()) add_row(v.term->name, v.term->components, v.term->is_hard, v.max_abs_residual);
  }

  // A new shape's display levels are made before the window's view is locked (tens of ms).
  std::shared_ptr<const std::vector<DisplayLevel>> display_levels;
  std::vector<std::string> part_names;
  if (published_shape_generation_ != shape_generation_) {
    std::vector<int> face_part;
    const ShapeSegmentation* seg = session_->segmentation();
    if (seg && seg->face_part.size() == session_->shape().mesh.triangles.size()) {
      face_part = seg->face_part;
      for (const auto& part : seg->parts) part_names.push_back(part.name);
    }
    display_levels = std::make_shared<const std::vector<DisplayLevel>>(DisplayLevels(
        session_->shape().mesh, face_part, static_cast<int>(part_names.size()), kDisplayCellsPerSide));
  }

  std::lock_guard<std::mutex> lock(mutex_);
  WorkerView& v = view_;
  v.has_session = true;
  v.design = solver.design();
  if (list_terms || whole) v.terms = std::move(rows);
  v.max_hard_residual = worst;
  v.hard_tolerance_mm = solver.options().hard_tolerance_mm;
  if (whole) {
    v.containment_margins = whole->containment.margins;
    v.containment_ok = whole->containment.is_ok;
    v.min_margin = whole->containment.min_margin_mm;
    v.has_outside = whole->outside.has_value();
    if (whole->outside) v.outside_ok = whole->outside->is_ok, v.outside_margin = whole->outside->min_margin_mm;
    v.verdict_message = whole->VerdictMessage();
  }
  if (display_levels) {  // a new shape, made above
    v.shape_mesh = std::make_shared<Mesh>(session_->shape().mesh);
    v.display_levels = std::move(display_levels);
    v.part_names = std::move(part_names);
    v.shape_version++;
    published_shape_generation_ = shape_generation_;
  }
  v.fabrication = session_->mechanism().fabrication;
  v.shape_edit = session_->shape_edit();
  v.fixed = solver.fixed_scalars();
  v.last_action = action;
  v.message = action;
  v.message_is_error = false;
  v.rejected_by.clear();
  v.conflict.clear();
  if (report) {
    v.last_report = *report;
    if (!report->accepted()) {
      v.message = action + ": rejected, " + report->message;
      v.message_is_error = true;
      v.rejected_by = report->violated;
      v.conflict = report->conflict;
    }
  }
  v.is_paused = paused_;
  v.can_undo = history_.can_undo();
  v.can_redo = history_.can_redo();
  v.undo_label = history_.next_undo();
  v.redo_label = history_.next_redo();
  v.version++;
}

}  // namespace cogform::gui
