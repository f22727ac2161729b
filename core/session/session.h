// One retargeting session: template + target shape + design + the log of steps. The CLI, the
// GUI and the tests all drive this one object.
#pragma once

#include <chrono>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geometry/background_shape_field.h"
#include "geometry/containment_check.h"
#include "geometry/shape_segmentation.h"
#include "geometry/target_shape.h"
#include "session/conflict_explanation.h"
#include "session/edit.h"
#include "kinematics/forward_simulation.h"
#include "kinematics/motion_verdict.h"
#include "model/design.h"
#include "session/placement.h"
#include "session/session_state.h"
#include "solver/mechanism_solver.h"

namespace cogform {

struct LoadedDesign;  // io/design_reader.h: a design.json read back

struct StepRecord {
  std::string action;  // "drag wheel_rl", "release wheel_rl", ...
  StepReport report;
};


struct SessionOptions {
  ShapeOptions shape;
  SolverOptions solver;
  bool has_offset = false;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // moves the placed mechanism (mm)
  std::string design_path;  // continue from a design.json written before (same shape options)
  // The shape's moving parts (FORMAT.md, "Segmentations"), read once the shape is placed; the
  // solver then keeps containment per part.
  std::string segmentation_path;
};

// "X,Y,Z" in mm, the --offset of the CLI and the editor.
Result<Eigen::Vector3d> ParseOffset(const std::string& text);

// The automatic fit (issue 12): placements screened, the best few solved, one kept.
struct FitOptions {
  bool whole_teeth = true;  // round every gear train to whole teeth as part of the fit
  int solved = 10;          // placements that get the full local solve (4 times as many may be
                            // tried when the constraints cannot be met from them)
  int max_solves_per_placement = 4;  // full solves in a row while each still gains, for the
  int polished = 4;                  // this many valid ones with the least containment energy
  // Wall-clock budget of the search, s: no new placement is solved after 60 % of it (once two
  // have been) or once three are contained, none is polished once two are contained, and no more
  // polishing after 85 %; what is left goes to rounding and the motion
  // check, where the first candidate is always rounded, simulated and given one repair round.
  // Infinity: only the counts above bound the work, so the same input always gets the same fit.
  double seconds = 8;
  // Called with what the fit does and the share done; returning false cancels (the best result
  // so far is kept).
  std::function<bool(const std::string& stage, double fraction)> progress;
};

struct FitAttempt {
  Placement placement;
  double screen_energy = 0;  // containment energy of the placed template before any solve, plus
                             // 1e4 / mm^2 times the square of its largest hard residual
  bool valid = false;        // the hard constraints hold after the local solve
  bool contained = false;    // Embree's check passes
  double containment_energy = 0, margin_mm = -1e300;
  std::string worst;         // the inside (or outside) component with the least margin
  bool motion_checked = false, motion_clear = false;  // simulate's check of the kept candidates
  double score = -1e300;     // what ranks contained attempts (see Session::Fit)
  std::string note;          // why this one lost, or what happened to it
  double seconds = 0;
};

// What Session::KeepMotionClear did: the last simulation of the design's drivers, and the
// pairs it held apart for their motion.
struct MotionCheck {
  std::optional<SimulationResult> simulation;   // empty when the drivers could not be simulated
  std::string error;                            // why not
  std::vector<std::pair<int, int>> held_apart;  // pairs kept farther apart at rest for their motion
  std::vector<int> held_inside;                 // parts kept deeper inside at rest for their motion
  bool out_of_time = false;                     // still colliding when its time was spent
  MotionVerdict verdict() const { return simulation ? JudgeMotion(*simulation) : MotionVerdict{}; }
  bool clear() const { return simulation && verdict().clear(); }
};

struct FitReport {
  int screened = 0;              // placements scored before solving
  std::vector<FitAttempt> attempts;  // the ones solved, in the order they were ranked
  int chosen = -1;               // index into attempts, -1 when none is valid
  bool contained = false, whole_teeth = false, cancelled = false;
  bool motion_clear = false;     // the kept one's drive and steering sweeps keep d_gap (as simulate checks)
  std::optional<MotionCheck> motion;  // that check, when it was made on the state the fit leaves
  std::string message;           // one paragraph in plain words: what was kept, or why nothing fits
  double seconds = 0;
};

// What Session::RefineShape did with the edited shape's own field.
enum class ShapeRefinement {
  kNothing,   // none was being built, or (not waiting) it is not ready yet
  kTaken,     // taken without a solve: the shape was restored (undo, redo, a session file)
  kReSolved,  // taken, and the design re-solved in it (the log's last entry)
  kNotBuilt,  // it could not be built or taken: the warped field stays, warnings().back() says why
};

class Session {
 public:
  static Result<std::unique_ptr<Session>> Open(const std::string& template_path, const std::string& shape_path,
                                               const SessionOptions& options);
  static Result<std::unique_ptr<Session>> Open(MechanismTemplate t, const std::string& shape_path,
                                               const SessionOptions& options);

  const MechanismTemplate& mechanism() const { return *template_; }
  const TargetShape& shape() const { return *shape_; }
  const Design& design() const { return solver_->design(); }
  MechanismSolver& solver() { return *solver_; }
  const MechanismSolver& solver() const { return *solver_; }
  const std::vector<StepRecord>& log() const { return log_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

  // One drag step towards target, and the release that keeps the user constraint: what an edit
  // script's drag does, one target at a time, for the editor's mouse. Recorded in the log like it.
  // A refused step says what conflicts (session/conflict_explanation.h): found at the first
  // refusal of a drag, and given again for the later refused steps of the same drag.
  StepReport DragStep(int component, const Eigen::Vector3d& target);
  StepReport Release(int component);
  // The editor's paused mode: the user constraint is placed, nothing is solved (not logged).
  void PlaceWithoutSolving(int component, const Eigen::Vector3d& target);
  // A full solve, logged under action.
  StepReport SolveFully(const std::string& action);
  // A state that breaks hard constraints is repaired by projection or refused, never shown as
  // solved: what names it in the log and the error ("the template's initial state", "the saved
  // design"), which lists what it broke before the projection. Gives the worst residual there
  // was to repair (0: none).
  Result<double> RepairOrRefuse(const std::string& what);

  // Applies one edit; a rejected drag step is recorded and the edit goes on with the next target.
  Status Apply(const Edit& edit);
  Status ApplyAll(const std::vector<Edit>& edits);
  // Places the template in the shape with no drags: screens turns, scales and shifts of the
  // template's own state, solves the most promising ones from where they start, and keeps the
  // best valid one (contained first, then the larger containment margin and the scale closer
  // to the template's). With options.whole_teeth the kept one is rounded to whole teeth (the
  // next-best is tried when rounding fails). The session then holds the result.
  FitReport Fit(const FitOptions& options = {});
  // Simulates every driver as `cogform simulate` does. A pair of parts that only its motion
  // brings closer than d_gap (a wheel steered into a motor) is held apart at rest by what it
  // lacked and the design solved again, at most three times, while it stays valid and contained; when
  // a repair would break either, it is taken back. The session then holds the result.
  // seconds: no repair round starts after that long, the first excepted (each round simulates
  // the motion again); the check then says it ran out of time.
  MotionCheck KeepMotionClear(double seconds = std::numeric_limits<double>::infinity());
  // A fresh solver on the same template and shape, started from design (for replays).
  Status Reset(const Design& design);
  // The moving parts of the shape (SessionOptions::segmentation_path), null without one.
  const ShapeSegmentation* segmentation() const { return segmentation_ ? &*segmentation_ : nullptr; }

  // Shape editing (paper 6.2): edit is relative to the shape as loaded. The edited shape gets its
  // exact queries at once, and the loaded shape's distance field read through the edit's maps
  // (SdfGrid::Warped: it never claims more room than the edited shape has), and the mechanism is
  // re-solved inside it: a valid state within milliseconds. The edited mesh's own field is built
  // on a thread meanwhile (a uniform scale needs none); RefineShape takes it. An edit that cannot
  // be applied leaves the session as it was and says why. Edit scripts (Apply) wait for the field.
  // build_own_field false: a preview (the editor's slider while it moves), solved in the warped
  // field alone; an EditShape with true, of this edit or another, then builds the field.
  Status EditShape(const ShapeEdit& edit, bool build_own_field = true);
  const ShapeEdit& shape_edit() const { return shape_edit_; }
  // Whether the edited shape's own distance field is still being built.
  bool is_refining_shape() const { return pending_field_ != nullptr; }
  // Takes the edited shape's own field and Embree's tree for queries once they are built (wait:
  // waits for them) and re-solves in them (logged as "exact shape field", timed from the edit:
  // what the edit took before it had a warped field to start on), unless the shape was restored
  // (RestoreSnapshot). A field that could not be built leaves the warped one, which is safe, and
  // a warning.
  ShapeRefinement RefineShape(bool wait);
  // Fabrication parameters changed live (d_O, d_gap, minimum teeth): the constraints are rebuilt
  // and the mechanism re-solved; refused, with the session unchanged, when no valid state exists.
  Status SetFabrication(const FabricationParameters& fabrication);
  // The state undo, redo and session files work with, and its exact restoration (no solve; an
  // edited shape's own field follows as for EditShape, taken by RefineShape without a solve).
  SessionState Snapshot() const;
  Status RestoreSnapshot(const SessionState& state);
  const SessionOptions& options() const { return options_; }

  // Containment verified with Embree's exact signed distance on a dense sample set.
  ContainmentCheck VerifyContainment() const;
  // Parts kept outside the shape, by the same exact distance (empty and ok when there are none).
  ContainmentCheck VerifyOutside() const;
  // Linear speed (mm per driver radian) of each driven wheel, through its gear train.
  std::vector<std::pair<std::string, double>> WheelSpeeds() const;
  Design initial_design() const { return initial_; }

 private:
  Session() = default;
  void Record(const std::string& action, const StepReport& r) { log_.push_back({action, r}); }
  void RoundTeeth();
  // What conflicts with a refused step, from the solver's state before it: added to the report
  // (members and a sentence in the message).
  void ExplainRefusal(const ConflictRequest& request, StepReport* r) const;
  // A fresh solver at design takes the session's place, with an empty log; the ones it replaces
  // are handed back (the fit keeps a fallback so).
  struct Replaced {
    std::unique_ptr<MechanismSolver> solver;
    std::vector<StepRecord> log;
  };
  Result<Replaced> ReplaceSolver(const Design& design);
  // A new solver on the current template and shape at design, holding fixed without solving.
  Result<std::unique_ptr<MechanismSolver>> MakeSolver(const TargetShape& shape, const Design& design,
                                                      const std::vector<FixedScalar>& fixed) const;

  std::unique_ptr<MechanismTemplate> template_;
  // The shape edited by `edit` from the loaded one, on the warped field (EditShape); *exact: whether
  // that field is already the edited shape's own.
  Result<std::unique_ptr<TargetShape>> WarpedShape(const ShapeEdit& edit, bool* exact) const;
  // Starts building the current shape's own field (none when exact), replacing one under way.
  void BuildShapeFieldOnTheSide(bool exact, bool resolve);

  std::unique_ptr<TargetShape> shape_;
  Mesh loaded_mesh_;       // the placed shape before any shape edit
  SdfGrid loaded_grid_;    // its distance field, which an edit's warp reads
  ShapeEdit shape_edit_;
  std::unique_ptr<BackgroundShapeField> pending_field_;  // the current edited shape's own field, being built
  bool pending_resolves_ = false;                     // re-solve when it is taken (not after a restore)
  std::chrono::steady_clock::time_point pending_since_;  // the edit's start: the field's step is timed from it
  std::vector<std::unique_ptr<BackgroundShapeField>> cancelled_fields_;  // stopping; dropped once done
  std::unique_ptr<MechanismSolver> solver_;
  std::optional<ShapeSegmentation> segmentation_;
  SessionOptions options_;
  Design initial_;
  std::vector<StepRecord> log_;
  std::vector<std::string> warnings_;
  // The explanation of the current drag's first refusal (component -1: none yet).
  int explained_drag_ = -1;
  std::vector<ConflictMember> drag_conflict_;
  std::string drag_conflict_sentence_;
};

// A design's coordinates are in the frame of the shape as it was placed: an error when the
// design (read from source) was made with the shape placed differently.
Status CheckShapePlacement(const std::string& source, const LoadedDesign& design, const TargetShape& shape);

// The size of the mechanism's box (x, y along the ground, z up) over its non-ground parts, mm.
Eigen::Vector3d MechanismExtent(const MechanismTemplate& t);

}  // namespace cogform
