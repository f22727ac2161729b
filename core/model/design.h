// The current values of every parameter of a retargeted mechanism (the state vector p of the
// paper), plus the user's placement constraints. Plain data: copyable for undo and last-valid.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "model/mechanism_template.h"

namespace cogform {

struct ComponentState {
  double x[3];             // position, mm
  double d[3];             // unit axis
  double s[kScalarCount];  // type scalars
};

// Whether two states are equal bit for bit: the solver's caches key on the very state they saw.
bool SameStates(const std::vector<ComponentState>& a, const std::vector<ComponentState>& b);

struct UserConstraint {
  int component = -1;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  // mm
  double priority = 1;  // weight of this preference against the others (paper 8.3.1)
};

struct Design {
  std::vector<ComponentState> parts;
  std::vector<UserConstraint> user;

  static Design FromTemplate(const MechanismTemplate& t);
  Eigen::Vector3d position(int i) const { return {parts[i].x[0], parts[i].x[1], parts[i].x[2]}; }
  Eigen::Vector3d axis(int i) const { return {parts[i].d[0], parts[i].d[1], parts[i].d[2]}; }
  void SetPosition(int i, const Eigen::Vector3d& p) {
    for (int k = 0; k < 3; ++k) parts[i].x[k] = p[k];
  }
  int UserConstraintOf(int component) const;  // index into user, -1 when none
};

// A gear with teeth less than whole by more than this is refused for printing.
constexpr double kWholeTeethTolerance = 1e-6;
inline bool IsWholeTeeth(double teeth) { return std::abs(teeth - std::round(teeth)) <= kWholeTeethTolerance; }
// Every spur and bevel gear of the design has whole teeth (what printing needs).
bool HasWholeTeeth(const MechanismTemplate& t, const Design& d);

// The face of wide part i that nothing is attached to, as the sign of `along` in its samples
// (+1: the face at position + axis * half length): a part FIXed flush with an axle's end
// (`"at": "end+"` / `"end-"`) is carried from one face only, and the other looks away from the
// axle. 0 when the part has no such face (an axle through it, or no FIX at an end).
int FreeFace(const MechanismTemplate& t, const Design& d, int i);

}  // namespace cogform
