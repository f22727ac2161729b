// One verdict on a simulated motion, for every place that judges one (`cogform simulate`, the
// retarget and its fit, the editor's Simulate button): the first of a part of the shape that
// would tear, a lock-up, a collision and a part carried out of the shape.
#pragma once

#include <string>

#include "kinematics/forward_simulation.h"

namespace cogform {

// A rigid part's handles agree to a micrometre (the linkage closes to 1e-4 mm): beyond it the
// printed part would tear.
constexpr double kPartSpreadMm = 1e-3;

struct MotionVerdict {
  enum class Kind { kClear, kPartTears, kLocksUp, kCollides, kLeavesTheShape };
  Kind kind = Kind::kClear;
  std::string message;  // plain words with the parts, the amount and the driver; "" when clear
  bool clear() const { return kind == Kind::kClear; }
};

MotionVerdict JudgeMotion(const SimulationResult& result);

}  // namespace cogform
