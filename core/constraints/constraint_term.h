// One constraint instance of a design: a residual block with the components it reads and the
// parameter blocks it takes, in order. Hard terms are the manifold the solver projects onto.
#pragma once

#include <ceres/cost_function.h>

#include <memory>
#include <string>
#include <vector>

namespace cogform {

enum class ConstraintCategory { kMechanical, kFunctional, kCollision, kContainment, kUser };
const char* CategoryName(ConstraintCategory c);

// mm (or the bound's unit): far below any printer's resolution, far above the tolerance.
constexpr double kSolverSlack = 1e-3;

enum class Block { kPosition, kAxis, kScalars };

struct BlockRef {
  int component;
  Block block;
};

struct ConstraintTerm {
  std::string name;       // what a user reads: "TOUCH gear_a with pinion: gear_mesh"
  std::string functor;    // the residual's functor, e.g. "gear_mesh"
  ConstraintCategory category;
  std::vector<int> components;
  bool is_hard = true;
  // The solver minimises cost; validity is judged on check. They differ for inequalities only:
  // the solver aims kSolverSlack inside every hinge, so that Gauss-Newton, which chatters across
  // an active hinge, settles on the feasible side instead of crawling at the boundary.
  std::shared_ptr<ceres::CostFunction> cost;
  std::shared_ptr<ceres::CostFunction> check;
  std::vector<BlockRef> blocks;
  std::string json_path;  // template declaration it came from, when any
};

}  // namespace cogform
