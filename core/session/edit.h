// One edit of a session, as a user makes it with the mouse or an edit script gives it
// (io/edit_script.h reads them; Session::Apply makes them).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "geometry/shape_edit.h"

namespace cogform {

struct Edit {
  enum class Kind { kDrag, kRemoveUserConstraint, kSet, kPriority, kSolve, kRoundTeeth, kShape };
  Kind kind;
  int component = -1;
  std::vector<Eigen::Vector3d> path;  // drag: the targets of successive drag steps (mm)
  bool release = true;                // drag: release at the end
  bool keep_fixed = false;            // set: hold the value in later solves ("fix": true)
  int slot = -1;                      // set: which scalar
  double value = 0;                   // set: the new value; priority: the weight
  std::string json_path;
  bool relative = false;  // drag ("by"): path holds offsets from where the part is when the edit starts
  ShapeEdit shape;        // shape: the edit of the loaded shape it makes (not one on top of the last)

  // The drag's target at a step, for a part that was at `start` when the edit began.
  Eigen::Vector3d Target(size_t step, const Eigen::Vector3d& start) const {
    return relative ? Eigen::Vector3d(start + path[step]) : path[step];
  }
};

}  // namespace cogform
