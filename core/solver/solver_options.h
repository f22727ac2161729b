// Options of the differential-manipulation solver, with units, and their validation.
#pragma once

#include <string>
#include <vector>

#include "util/result.h"

namespace cogform {

enum class ProjectionMethod {
  kFast,   // Ceres Levenberg-Marquardt on the block-sparse Jacobian, warm started
  kPaper,  // the paper's BFGS on Eq. 8 (ceres::GradientProblemSolver), kept as a baseline
};
const char* ProjectionMethodName(ProjectionMethod m);

struct SolverOptions {
  ProjectionMethod method = ProjectionMethod::kFast;
  double hard_tolerance_mm = 1e-6;     // a state is valid when every hard residual is below this
  double containment_weight = 100;     // lambda of Eq. 6
  double containment_safety_mm = 0.15; // extra clearance so the exact check agrees with the grid
  double initial_step_mm = 0.5;        // Delta: the largest move of the containment step
  double min_step_mm = 0.125;          // halving stops below this
  int max_iterations = 200;            // per Ceres solve
  // The fast method starts a drag step where the last step's motion continues, when the same part
  // is dragged on (solver/drag_continuation.h); off (`--no-continue-drags`), every step starts
  // where the last one ended, as the paper's does.
  bool continue_drags = true;
  // A projection that stops gaining while far from the manifold ends early (0: never): once its
  // cost is above stall_cost and fell by less than stall_share over the last stall_iterations
  // iterations. A refused step's projection plateaus (WIND-UP's far drag: at 8e3 from iteration
  // 40 of 200) while one that is met falls by orders of magnitude; off for edits, on for the
  // tests a conflict's explanation makes (ConflictTestOptions).
  int stall_iterations = 0;
  double stall_share = 0.05;
  double stall_cost = 1;
  // Pairs whose bounding spheres are closer than d_gap plus this are near: checked, and their
  // samples this close to contact get residuals in the projection. Any margin keeps only valid
  // states (a pair that comes near during a projection is checked after it and the projection
  // goes on), so it is a matter of speed: fewer rows against more rounds. 1.5 mm against 3 on
  // the 6 documented scripts: every median lower (WIND-UP 8.2 -> 3.9 ms, TAPPING 2.0 -> 1.6,
  // ROTORS 2.4 -> 1.8) and WIND-UP's 4 refused steps met; on 16 generated ones, 96 refused steps
  // against 105. 1 mm was slower again (WIND-UP 20.9 ms, its 4 refused).
  double broad_phase_margin_mm = 1.5;
  // A drag step of a mechanism of at least local_drag_min_parts parts (0: never) solves only the
  // parts within local_drag_hops hard terms of the dragged one, and holds the rest where they are
  // (solver/part_graph.h); when that finds no valid state, the whole mechanism is solved. Every
  // term the step can change is checked, so what is kept is as valid as a whole solve's. Below the
  // size, a whole step costs a few ms and moves every part a little, as the paper's does.
  int local_drag_min_parts = 400;
  int local_drag_hops = 4;
  // Pull towards the projection's start (0: none). It only has to pin the directions no hard term
  // sees, and its bias on the hard residuals grows with its square: at 1e-3 it left about 2e-5 mm,
  // above the tolerance, so every projection took a second solve. 3e-5 was faster still on
  // TAPPING but led the WIND-UP and bevel-pair scripts to other, worse, designs.
  double proximal_weight = 1e-4;
  double hard_weight = 1e3;            // weight of hard terms in the full (release) solve
  int max_full_iterations = 60;        // of the penalty solve on release
  int max_descent_steps = 40;          // projected gradient steps on release
  // Template declarations (JSON paths: "connections[2]", "functional[0]") whose hard terms are left
  // out, as if the template did not declare them; their pairs stay exempt from collision. Used to
  // find which declarations a refused edit conflicts with (session/conflict_explanation.h).
  std::vector<std::string> without_declarations;
  // When not empty, only these components take part: the others hold still, are in no collision
  // pair and no containment term. With without_declarations, a set of declarations is tried on
  // the parts it names alone (the fast method; the ones left out must be named by no term kept).
  std::vector<int> only_components;
  // Of those, the ones a set reads only by their sizes: their place and axis hold still and they
  // are in no collision pair (a scale group's members that no joint of the set names).
  std::vector<int> sizes_only;

  Status Validate() const;
};

}  // namespace cogform
