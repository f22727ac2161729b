// The solver off the UI thread. The window posts commands; drag targets coalesce (the newest
// target wins), everything else runs in order. After each command the worker publishes a copy of
// the last valid state with its figures, so the window waits only as long as it chooses to and
// never shows a state that breaks a hard constraint. Undo and redo live here because every edit
// passes through.
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "fabrication/fab_options.h"
#include "geometry/display_mesh.h"
#include "gui/camera.h"
#include "gui/window_figures.h"
#include "io/edit_script.h"
#include "kinematics/forward_simulation.h"
#include "session/edit_history.h"
#include "session/session.h"

namespace cogform::gui {

struct TermRow {
  std::string name;
  std::vector<int> components;
  bool is_hard = false;
  bool is_violated = false;  // hard and above the tolerance, or soft and not zero
  double residual = 0;
};

// The last export (cogform export from the editor): what it wrote and what to show of it.
struct ExportResult {
  std::string folder;
  bool is_ok = false;                 // every check of the exported meshes passed
  std::vector<std::string> failures;  // the checks that did not, in plain words
  std::vector<std::string> notes;     // what the export decided (fused parts, bores, openings)
  std::string summary;
  std::vector<std::string> parts;
  std::shared_ptr<const Mesh> cutaways;    // the body's cutaways (world, design pose)
  std::shared_ptr<const Mesh> fixations;   // struts, bearings, holders
};

// The shape's display levels (geometry/display_mesh.h), coarsest first: grids of 90 and 180
// cells over its longest side, and the mesh itself for close views.
inline const std::vector<int> kDisplayCellsPerSide = {90, 180, 0};

// What the window draws, published by the worker.
struct WorkerView {
  uint64_t version = 0;
  bool has_session = false;
  std::shared_ptr<const MechanismTemplate> mechanism;  // ids and kinds for drawing
  Design design;                                       // the last valid state
  std::vector<TermRow> terms;
  double max_hard_residual = 0;
  double hard_tolerance_mm = 0;  // the solver's: a state is valid below it
  std::vector<std::pair<std::string, double>> containment_margins;
  bool containment_ok = true;
  double min_margin = 0;
  // Of the parts kept outside the shape (propellers above a body), when the template has any.
  bool has_outside = false, outside_ok = true;
  double outside_margin = 0;
  std::string verdict_message;  // the design's verdict after whole edits, as the CLI words it ("" when valid)
  std::shared_ptr<const Mesh> shape_mesh;    // replaced when the shape changes
  // It as drawn, coarsest first (kDisplayCellsPerSide): the body and the segmentation's moving
  // parts (named in part_names) at each level.
  std::shared_ptr<const std::vector<DisplayLevel>> display_levels;
  std::vector<std::string> part_names;
  uint64_t shape_version = 0;
  FabricationParameters fabrication;
  ShapeEdit shape_edit;
  std::vector<FixedScalar> fixed;
  // The last step and the messages for the status bar, in plain words.
  std::string last_action;
  StepReport last_report;
  std::string message;
  bool message_is_error = false;
  std::vector<Violation> rejected_by;    // hard constraints that refused the last rejected step
  std::vector<ConflictMember> conflict;  // and what it conflicts with (its message says it in words)
  bool is_busy = false;                  // commands waiting or running
  bool is_refining_shape = false;        // an edited shape's own distance field is being built (WaitIdle waits)
  bool is_paused = false;
  bool can_undo = false, can_redo = false;
  std::string undo_label, redo_label;
  std::string template_path, shape_path;
  std::optional<CameraPose> loaded_camera;  // the camera of a session just loaded, if it kept one
  uint64_t loaded_view_version = 0;
  // The last forward simulation and the design it moved (stale once the design changes).
  std::shared_ptr<const SimulationResult> simulation;
  std::shared_ptr<const Design> simulated_design;
  uint64_t simulation_version = 0;
  // The automatic fit running (its step and how far), and what the last one said.
  bool is_fitting = false;
  std::string fit_stage;
  double fit_fraction = 0;
  std::string fit_message;
  // An export running (its step and how far) or done.
  bool is_exporting = false;
  std::string export_stage;
  double export_fraction = 0;
  std::shared_ptr<const ExportResult> export_result;
  uint64_t export_version = 0;
};

struct Command {
  enum class Kind {
    kOpen,          // template_path + shape_path (+ options)
    kOpenSession,   // path
    kSaveSession,   // path + camera (the view kept with it)
    kWriteReport,   // path + figures (design.json plus the window's figures)
    kDragTo,        // component + target: one pinned drag step
    kRelease,       // component (+ target while paused): sticky user constraint, full solve
    kEdit,          // an edit-script edit: set, remove user constraint, priority, solve, round teeth
    kFabrication,   // fabrication
    kShapeEdit,     // shape_edit; value != 0: a preview while the slider moves (no undo entry, no own field)
    kPause,         // value != 0 pauses the optimisation; resuming solves with what was placed
    kUndo,
    kRedo,
    kSimulate,      // forward simulation of the current design (value: samples per driver)
    kExport,        // printable parts of the current design into path (fab)
    kFit,           // the automatic fit (Session::Fit): placements searched, the best kept
  };
  Command(Kind k) : kind(k) {}  // NOLINT: implicit, so Post({Command::Kind::kUndo}) reads well
  Kind kind;
  int component = -1;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double value = 0;
  Edit edit{};
  FabricationParameters fabrication;
  ShapeEdit shape_edit;
  std::string path, template_path, shape_path;
  SessionOptions options;
  CameraPose camera;
  WindowFigures figures;
  FabOptions fab;
};

class SolverWorker {
 public:
  // on_command_done runs on the worker's thread after each command (the editor wakes its window
  // with it, so a finished solve is drawn at once while the window otherwise waits for input).
  explicit SolverWorker(std::function<void()> on_command_done = {});
  ~SolverWorker();
  void Post(Command c);
  // A copy of the newest published view (cheap: the big parts are shared).
  WorkerView View() const;
  // Blocks until every posted command has run (scripts and the exit path use it).
  void WaitIdle() const;
  // Blocks until every posted command has run or `seconds` have passed; says whether they ran.
  // Unlike WaitIdle it does not wait for an edited shape's own field (that takes seconds).
  bool WaitCommandsFor(double seconds) const;
  std::vector<double> step_milliseconds() const;  // every drag step so far
  // Asks a running export to stop; it then leaves its folder as it was.
  void CancelExport() { cancel_export_ = true; }
  // Asks a running fit to stop; it keeps the best placement found so far.
  void CancelFit() { cancel_fit_ = true; }

 private:
  void Run();
  bool AllCommandsRan() const { return queue_.empty() && !running_command_; }  // with mutex_ held
  void Execute(const Command& c);
  void Publish(const std::string& action, const StepReport* report);
  void PushHistory(const std::string& label);
  void Fail(const std::string& message);
  void Export(const Command& c);
  // The edited shape's own distance field, once its thread has built it (wait: waiting for it),
  // re-solved in and shown; nothing when no field is being built.
  void TakeShapeField(bool wait);
  void Fit();

  mutable std::mutex mutex_;
  mutable std::condition_variable wake_, idle_;
  std::deque<Command> queue_;
  bool running_command_ = false;
  bool stop_ = false;
  std::atomic<bool> cancel_export_{false};
  std::atomic<bool> cancel_fit_{false};
  WorkerView view_;
  std::vector<double> step_ms_;
  const std::function<void()> on_command_done_;

  // Owned by the worker thread only.
  std::unique_ptr<Session> session_;
  EditHistory history_;
  bool paused_ = false;
  int dragging_ = -1;
  uint64_t shape_generation_ = 0, published_shape_generation_ = ~uint64_t(0);
  std::thread thread_;
};

}  // namespace cogform::gui
