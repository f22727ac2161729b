// Differential manipulation (paper 5.2 and 6.1) of one design. The Ceres problems are built once
// per design and reused between steps; only the set of near collision pairs changes. A state
// whose hard residual exceeds the tolerance is never kept: the step is rejected and the report
// names the constraints that stayed violated.
#pragma once

#include <array>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "constraints/connected_set.h"
#include "constraints/collision_pair.h"
#include "constraints/constraint_term.h"
#include "geometry/sdf_grid.h"
#include "geometry/shape_segmentation.h"
#include "model/design.h"
#include "solver/drag_continuation.h"
#include "solver/part_graph.h"
#include "solver/solver_options.h"
#include "util/result.h"

namespace cogform {

// A hard constraint that a state breaks: which term, between which components, by how much. Kept
// as a value so that the editor can tint the components and the CLI word it, each its own way.
struct Violation {
  std::string term;             // the term's name: "TOUCH gear_a with pinion: gear_mesh"
  std::vector<int> components;  // indices into the template's components
  double off_by = 0;            // mm, or the term's own unit
  std::string declaration;      // the template's JSON path the term comes from ("" for collisions)
};
// "name (off by v)": how reports, files and messages word a violation.
std::string Describe(const Violation& v);
// The first at most `most` of them, each described, joined by "; ".
std::string Describe(const std::vector<Violation>& v, size_t most);

// One of the things that cannot all hold together when an edit is refused: the edit itself, a
// parameter the user holds, or a declaration of the template (session/conflict_explanation.h).
struct ConflictMember {
  std::string what;             // in the template's words: "gear_rear meshing with gear_b (connections[7])"
  std::vector<int> components;  // to highlight
  std::string json_path;        // the template declaration, when it is one
};

// What a step came to, as a value: callers decide on it, and StepReport::message is made from it
// (OutcomeWords) for the CLI and the GUI.
enum class StepOutcome {
  kMoved,            // a drag was followed
  kSolved,           // a release or a full solve ended at a valid state
  kProjected,        // the state was projected onto the hard constraints
  kSet,              // scalars set; the mechanism re-solved around them
  kFixed,            // ... and held from then on
  kRejected,         // the solver found no valid state; the kept state is as it was
  kNotDraggable,     // refused before any solve: no such component, or the ground
  kTargetNotFinite,  // refused before any solve
  kParameterFixed,   // refused before any solve: the template fixes the parameter
  kOutOfBounds,      // refused before any solve: the value is outside the parameter's bounds
};
bool IsAccepted(StepOutcome outcome);
// Refused by the request alone: no solve was made, so there is no conflict to explain.
bool IsRefusedBeforeSolving(StepOutcome outcome);
// "moved", "rejected: the mechanism cannot follow this drag", ...; a step that ended with parts
// poking out of the shape says so.
std::string OutcomeWords(StepOutcome outcome, bool pokes_out);

struct StepReport {
  StepOutcome outcome = StepOutcome::kRejected;
  std::string message;                 // plain words, for the CLI and the GUI
  std::vector<Violation> violated;     // hard constraints above the tolerance, worst first
  std::vector<ConflictMember> conflict;  // refused: the smallest set found that cannot all hold
  double max_hard_residual = 0;        // mm, of the state that is kept
  double energy = 0;                   // E of Eq. 6 (user + lambda * containment)
  double containment_energy = 0;       // its containment part, without lambda
  int iterations = 0;                  // solver iterations over all attempts
  int halvings = 0;                    // times Delta was halved
  // How many parts the step could move: all of them, but for a large mechanism's drag step that
  // was solved near the dragged part (SolverOptions::local_drag_min_parts).
  int parts_solved = 0;
  double milliseconds = 0;
  bool accepted() const { return IsAccepted(outcome); }
  // Sets outcome and message together; detail is added to the words (bounds, paths).
  void Conclude(StepOutcome o, bool pokes_out = false, const std::string& detail = "");
};

struct FixedScalar {
  int component, slot;
  double value;
};

struct TermValue {
  const ConstraintTerm* term;
  double max_abs_residual;  // hard: violation in mm (or the term's unit); soft: largest excess
};

class MechanismSolver {
 public:
  // grid may be null (no containment). The template must outlive the solver.
  // With a segmentation, its plane-cut parts add containment per part (MakePartContainmentTerms); it
  // is read during the call only.
  static Result<std::unique_ptr<MechanismSolver>> Create(const MechanismTemplate& t, const Design& initial,
                                                          const SdfGrid* grid, const SolverOptions& options,
                                                          const ShapeSegmentation* segmentation = nullptr);
  ~MechanismSolver();

  const Design& design() const { return valid_; }
  const MechanismTemplate& mechanism() const { return *template_; }
  const SolverOptions& options() const { return options_; }
  void set_method(ProjectionMethod m) { options_.method = m; }

  // Projects the current state onto the hard-constraint manifold (repairs a loaded state).
  StepReport Project();
  // One drag step: the component's position is pinned at target, the rest re-solved.
  StepReport Drag(int component, const Eigen::Vector3d& target);
  // End of a drag: unpin, keep a sticky user constraint at the target, solve fully.
  StepReport Release(int component);
  // Full solve of Eq. 7 from the current state (after removing a constraint, a set, ...).
  StepReport SolveFully();
  // A wall-clock time (steady clock, s) after which full solves stop early: the penalty solve
  // ends where it got to and no more descent steps start. Every state kept is still valid (each
  // was projected whole). Infinity, the default: no limit.
  void SetSolveDeadline(double steady_seconds) { solve_deadline_ = steady_seconds; }
  double solve_deadline() const { return solve_deadline_; }
  bool IsPastSolveDeadline() const;
  // More full solves, each from where the last stopped: one stops after its descent steps, and a
  // state far from its fit still gains from more (penguin: containment energy 25000 -> 2400). At
  // most `more`, while the containment energy is above zero, the solve before cut it by a tenth,
  // and stop() is false. stop() is asked once of every state: the first and each one a solve
  // leaves (a caller checks each there). last: the report of the solve that left the first
  // state; returns the last one's.
  StepReport SolveFullyWhileGaining(StepReport last, int more, const std::function<bool()>& stop);
  // Sets one scalar parameter (a radius, a length, teeth ...) and re-solves; rejected if
  // infeasible. With keep_fixed the value is held in every later solve (integer teeth for
  // printing) until ReleaseScalar.
  StepReport SetScalar(int component, int slot, double value, bool keep_fixed = false);
  // Several scalars set together, in one walk (scalars a constraint ties, such as the modules
  // of meshing gears, cannot move one at a time).
  StepReport SetScalars(const std::vector<FixedScalar>& values, bool keep_fixed = false);
  bool ReleaseScalar(int component, int slot);  // false when it was not fixed
  // Holds a scalar at its current value without solving (restoring a saved or undone state).
  void HoldScalar(int component, int slot);
  // Keeps an unconnected pair d_gap + extra_mm apart from now on, in every solve and check of
  // this solver (a pair whose motion, not its rest pose, comes too close); 0 goes back to d_gap.
  // False when the two are connected (no collision term) or extra_mm is negative.
  bool SetExtraCollisionGap(int a, int b, double extra_mm);
  double ExtraCollisionGap(int a, int b) const;  // 0 for a pair at d_gap or without a collision term
  // Keeps an inside part extra_mm deeper than d_O + d_gap from the shape's surface in every later
  // solve (a part whose motion, not its rest pose, leaves the shape); 0 goes back. False for a
  // part without a containment term (not inside, or no shape) or a negative extra_mm.
  bool SetExtraContainmentClearance(int component, double extra_mm);
  double ExtraContainmentClearance(int component) const;  // 0 unless set
  // How far the pair is beyond the gap it is held to now (mm, negative when closer; 1e300 for a
  // pair without a collision term), in the solver's collision measure.
  double CollisionSlack(int a, int b) const;
  // Goes back to a state this solver accepted before (trials that are not kept).
  void Restore(const Design& valid_state);
  bool IsFixed(int component, int slot) const;
  std::vector<FixedScalar> fixed_scalars() const;
  Status RemoveUserConstraint(int component);
  void SetUserPriority(int component, double priority);
  // Sets or moves a component's sticky user constraint without solving (placements made while
  // the optimisation is paused; the next SolveFully honours them).
  void SetUserTarget(int component, const Eigen::Vector3d& target);

  // Every term with its current residual at the valid state: the hard terms, the collision pairs
  // within reach (d_gap plus the broad-phase margin; every other pair is clear, residual 0), the
  // containment and the user terms.
  std::vector<TermValue> Evaluate() const;
  // The largest residual of a hard term at the valid state (what "solved" is judged by), mm;
  // violated, when given, gets the terms beyond the tolerance as "name (off by v)", worst first.
  double MaxHardResidual(std::vector<Violation>* violated = nullptr) const;
  const std::vector<ConstraintTerm>& hard_terms() const { return hard_; }
  int active_collision_pairs() const;
  // Calls visit(a, b), a < b, for every unconnected pair that may come within d_gap plus its
  // extra gap plus margin at d: those whose parts' balls (all samples and the proxy within
  // ReachDistance of the position) are that close. Any other pair is clear by the triangle
  // inequality, so its residual is exactly 0.
  void ForEachPairWithinReach(const Design& d, double margin, const std::function<void(int, int)>& visit) const;
  // How many pairs COLLISION applies to: the unconnected ones (paper Fig. 11's count).
  long long collision_pair_count() const { return connected_.unconnected_count(); }
  // The least a projection iteration can cost at the valid state (issue 15's Newton limit): the
  // hard problem's Jacobian evaluated once and its normal equations solved once by sparse Cholesky,
  // as Ceres times them inside the projection's own solver (the mean of a few iterations), ms; 0
  // when the solver made none. Leaves the state as it was.
  double NewtonLimitMilliseconds();  // in samples with residuals
  // E of Eq. 6 at the current valid state, and its containment part without lambda.
  double Energy() const { return UserEnergy(valid_, -1) + options_.containment_weight * ContainmentEnergy(valid_); }
  double ContainmentEnergy() const { return ContainmentEnergy(valid_); }
  // The containment energy of any state, valid or not (screening placements before a solve).
  double ContainmentEnergyAt(const Design& d) const { return ContainmentEnergy(d); }
  // The same, or infinity as soon as the sum passes `limit` (the terms are squares: the rest can
  // only add). Keeps no cache, so several threads may call it at once (screening placements).
  // It leaves out the free faces of outside parts (MakeFreeFaceExclusionTerm): a screened
  // placement has the template's own shaft lengths, and the solve lengthens a shaft to lift a hub
  // out of the shape; with them the screening ranked ROTORS' one fit in penguin.obj out of the
  // ten it solves.
  double ContainmentEnergyBelow(const Design& d, double limit) const;
  // The largest hard residual of any state (collisions of every pair included), mm.
  double MaxHardResidualAt(const Design& d) const { return MaxHardResidual(d, nullptr); }

 private:
  MechanismSolver();
  struct Problems;
  struct CollisionSlot;
  struct LocalScope;

  void RebuildSoftTerms();
  void UpdateCollisionSet();
  // Projection rounds until the near set settles, each of at most options_.max_iterations; the
  // fast method's rounds stop at `budget` iterations in all. Returns the iterations.
  int ProjectWork(int budget = std::numeric_limits<int>::max());
  int ProjectWithCeres(int max_iterations);
  int ProjectWithBfgs();
  int SolveFullWork();
  double MaxHardResidual(const Design& d, std::vector<Violation>* violated) const;
  // Connected, or one of them left out (SolverOptions::only_components): no COLLISION between them.
  bool IsConnected(int a, int b) const;
  // The slot of an unconnected pair, made the first time it is asked for (a cache: it changes
  // no solve); null for a connected pair.
  CollisionSlot* SlotOf(int a, int b) const;
  const CollisionSlot* FindSlot(int a, int b) const;
  // A pair's least sample slack beyond the gap it is held to, at d (NaN when one is not finite);
  // leaves every sample's slack in slack_scratch_. The residual: its largest penetration, 0 when
  // clear, 1e300 when not finite.
  double LeastCollisionSlack(int a, int b, const Design& d) const;
  double CollisionResidual(int a, int b, const Design& d) const;
  // The hard terms and the near collision pairs hold at work_ (what one projection can see).
  // When they do, what it measured is kept (ValidNearSetCheck) for the state it ends the projection at.
  bool IsValidNearSet() const;
  bool HasValidNearSetCheckAtWork() const;
  double ContainmentEnergy(const Design& d) const;
  double UserEnergy(const Design& d, int skip_component) const;
  // The energy's gradient per (component, block) the containment step moves; flat when zero,
  // and then no step length moves anything.
  struct EnergyGradient {
    std::map<std::pair<int, int>, std::array<double, kScalarCount>> blocks;
    double biggest = 0;  // largest coordinate
    bool is_flat() const { return !(biggest > 0); }
  };
  EnergyGradient EnergyGradientAtWork(int pinned, bool with_user);
  void StepDownEnergy(const EnergyGradient& gradient, double step_mm);
  void Pin(int component, bool pinned);
  void HoldScalars(int component, int extra_slot);
  StepReport Finish(StepReport r, double start_seconds);
  // The drag step's attempts (containment steps of halving Delta, each projected), on the scope
  // when there is one.
  StepReport DragAttempts(int component, const Eigen::Vector3d& target);
  // A large mechanism's drag step solves the parts near the dragged one (LocalScope). True when
  // there is a scope for dragging `component` from valid_: kept from the last step, or made now.
  bool BeginLocalScope(int component);
  void EndLocalScope();
  // The parts whose balls may come within reach of a free part's while each free part moves less
  // than LocalScope's margin: the scope's broad phase looks at these alone. From the parts'
  // proxy balls at work_ (ProxyBalls).
  void FindScopeCandidates(const std::vector<Eigen::Vector3d>& centre, const std::vector<double>& radius);
  // ContainmentEnergy, of a state that differs from valid_ only in the scope's free parts.
  double StepContainmentEnergy(const Design& d) const;
  // Each part's proxy ball at d (centre, radius), as the broad phase of the near set sees it.
  void ProxyBalls(const Design& d, std::vector<Eigen::Vector3d>* centre, std::vector<double>* radius) const;

  const MechanismTemplate* template_ = nullptr;
  const SdfGrid* grid_ = nullptr;
  SolverOptions options_;
  Design work_;   // parameter memory the Ceres problems point into
  Design valid_;  // last state that satisfied every hard constraint
  DragContinuation last_drag_;  // the last accepted drag step, where the next one starts
  Design anchor_; // where the current projection started (ProximalAnchor reads it)
  std::vector<ConstraintTerm> hard_;         // mechanical + functional
  std::vector<ConstraintTerm> containment_;  // one per inside component
  std::vector<ConstraintTerm> user_terms_;
  // COLLISION is every unconnected pair's (paper 5.2.2), but a pair gets its term, its slot, only
  // once it comes within reach: a 10,000-part template has 50M unconnected pairs, and a drag meets
  // a few per part. Slots are kept in pair order (the order their residual blocks are added in).
  std::unique_ptr<std::map<long long, CollisionSlot>> pairs_;
  std::vector<SampleSet> samples_;                     // per part, shared by every pair it is in
  std::vector<SampleReach> reach_;                     // per part: how far its samples reach
  ConnectedSet connected_;
  // Per part, when SolverOptions::only_components is given: 0 takes part, 1 left out (held
  // still), 2 by its sizes only (place and axis held); 1 and 2 are in no collision pair.
  std::vector<char> left_out_;
  double most_extra_ = 0;                              // the widest gap beyond d_gap of any pair
  std::vector<double> containment_extra_;              // per part: its clearance beyond d_O + d_gap (mm)
  int pinned_ = -1;
  double solve_deadline_ = std::numeric_limits<double>::infinity();
  // The states the near set and the worst residual were last found for: both depend on the state
  // alone (the near set also on the dragged part, the residual on the fixed scalars), so a step
  // that ends where its last projection did reuses them.
  std::vector<ComponentState> near_set_parts_;
  int near_set_pinned_ = -2;
  std::vector<ComponentState> last_projection_parts_;
  std::vector<FixedScalar> last_projection_fixed_;
  double last_projection_worst_ = 0;  // max hard residual at work_ after the last ProjectWork
  // A drag step measures the containment energy of the same state up to three times.
  mutable std::vector<ComponentState> containment_energy_parts_;
  mutable double containment_energy_ = 0;
  mutable std::vector<double> slack_scratch_;
  // The last IsValidNearSet that passed: the state, the largest hard-term residual, and its number,
  // which the near pairs' slots it measured carry. A projection stops at that state, and the near
  // set and the largest residual found next there read it instead of measuring every term and
  // sample again (TAPPING's documented median step 1.60 -> 1.55 ms). Bit for bit the same. It
  // holds until the next projection, a scope's beginning or end, or a pair's new gap.
  struct ValidNearSetCheck {
    std::vector<ComponentState> parts;
    double hard_worst = 0;
    long long number = 0;
    bool holds = false;
  };
  mutable ValidNearSetCheck check_;
  std::unique_ptr<Problems> problems_;
  PartGraph hard_graph_;               // parts and the hard terms that read them
  std::unique_ptr<LocalScope> scope_;  // null: every step solves the whole mechanism
};

}  // namespace cogform
