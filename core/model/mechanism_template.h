// A mechanical template (paper Section 4): components, their connections, the functional
// constraints, the drivers and the fabrication defaults. Immutable once loaded.
#pragma once

#include <Eigen/Core>
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "model/component_kind.h"
#include "util/result.h"

namespace cogform {

// A bound given as a share of the target shape's extent ("45% height"), alone or as the larger
// or smaller of it and a number of mm: the template scales with the shape. Resolved into plain
// millimetres when a session places the shape.
struct ShapeShare {
  double fraction = 0;  // 0.45 for "45%"
  char extent = 0;      // 'x' (length), 'y' (width), 'z' (height); 0: the bound is plain mm
  char combine = 0;     // 0: the share alone; '>': the larger of it and the bound's mm; '<': the smaller
  bool is_set() const { return extent != 0; }
};

struct ScalarBound {
  double lo = -1e300, hi = 1e300;
  ShapeShare lo_share, hi_share;  // when set, lo / hi are placeholders until resolved
  bool is_fixed() const { return lo == hi && !lo_share.is_set() && !hi_share.is_set(); }
  bool is_relative() const { return lo_share.is_set() || hi_share.is_set(); }
};

struct ComponentSpec {
  std::string id;
  ComponentKind kind;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // mm
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();     // unit
  std::array<double, kScalarCount> scalars{};          // slot meaning: KindInfo(kind).scalars
  std::array<ScalarBound, kScalarCount> bounds{};
  bool is_inside = false;  // must lie inside the target shape
  bool is_outside = false; // must stay outside it, but for the inner half where it is attached
  std::string json_path;   // where it was declared, for messages
};

// PARALLEL is an orientation constraint (paper 4.1.1): the pins of one planar linkage stay
// parallel. It joins no parts, so the pair is still kept collision free.
enum class ConnectionType { kFix, kSlide, kTouch, kParallel };
const char* ConnectionTypeName(ConnectionType type);

struct Connection {
  ConnectionType type;
  int a = -1, b = -1;    // component indices; for FIX/SLIDE b is the axle
  std::string at;        // FIX: "end+" / "end-" (flush with an axle end), "center" (steering)
  std::string json_path;
};

enum class FunctionalType { kParallel, kPerpendicular, kCoaxial, kEqualLinearSpeed, kMidplane, kEqualScalar, kProportional };
const char* FunctionalTypeName(FunctionalType type);

struct FunctionalSpec {
  FunctionalType type;
  std::vector<int> parts;  // parallel/perpendicular/coaxial: 2; midplane: part, a, b;
                           // equal_linear_speed: the wheels; equal: a, b; proportional: one
                           // entry per member (a part listed with two of the scalars appears twice)
  int slot = -1;           // equal: the scalar slot both parts share
  std::vector<int> slots;       // proportional: each member's scalar slot
  std::vector<double> values;   // proportional: each member's value in the template (the ratios)
  std::vector<std::pair<int, int>> axis_pairs;  // proportional: (a, b), b's distance from a's axis
  std::vector<double> axis_values;              // ... in the template
  int driver = -1;         // equal_linear_speed: the motor the trains start from
  double speed = 0;        // equal_linear_speed: target mm per motor radian, 0 = only equal
  std::string json_path;
};

// The fabrication parameters the solver works with (paper 4.1.3): the geometry of the export
// itself is configured by fabrication/fab_options.h.
struct FabricationParameters {
  double shell_thickness = 1.2;  // d_O, mm
  double min_gap = 0.5;          // d_gap, mm
  double min_teeth = 8;
  double gear_module = 1.0;      // mm
};

// The one check of fabrication parameters, wherever they come from (a template, a session file,
// the editor's panel): the first one out of its range, or none.
struct FabricationProblem {
  std::string key;   // its JSON key: "min_gap"
  std::string name;  // in words: "minimal gap d_gap"
  std::string why;   // "must be between 0 and 10 mm, not -1"
};
std::optional<FabricationProblem> CheckFabrication(const FabricationParameters& f);

struct Driver {
  int component = -1;
  std::string role;
  // The input's sweep for forward simulation (degrees of the driver): a drive turns a whole
  // cycle; a steer sweeps [lo, hi] and back. NaN: the role's default (steer: -25 to 25).
  double range_lo_deg = std::numeric_limits<double>::quiet_NaN();
  double range_hi_deg = std::numeric_limits<double>::quiet_NaN();
};

struct MechanismTemplate {
  std::string name;
  std::vector<ComponentSpec> components;
  std::vector<Connection> connections;
  std::vector<FunctionalSpec> functionals;
  std::vector<Driver> drivers;
  FabricationParameters fabrication;
  std::string source;  // file it came from

  int IndexOf(const std::string& id) const;
  int ground() const;  // index of the ground plane, -1 when none
};

// Turns every bound given as a share of the shape into millimetres for a shape of the given
// extent (x length, y width, z height, mm), and brings each scalar within its bounds. An error
// names the bound whose share falls below its other end (the shape is too small for it).
Status ResolveShapeBounds(MechanismTemplate* t, const Eigen::Vector3d& shape_extent);

}  // namespace cogform
