// Forward simulation (paper 6.3): every component's pose over each driver's input, the
// end-effector trajectories, and a collision check of the motion that the paper leaves to future
// work (8.4): unconnected parts must stay d_gap apart at every sample, and inside parts inside.
//
// This build moves gear trains (spin rates from the teeth, exact), rolling wheels (from the
// ground speed of the driven ones), rigid carriers turned by a steering input, and planar
// linkages: crank pins on driving disks, bars on pin joints, solved for loop closure at each
// sample from the previous one, with lock-ups and branch changes reported.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "geometry/shape_segmentation.h"
#include "geometry/target_shape.h"
#include "model/design.h"
#include "util/result.h"

namespace cogform {

struct SimulationOptions {
  int samples = 360;  // per driver
  const ShapeSegmentation* segmentation = nullptr;  // moving parts of the shape, carried by handles
  // false: poses and trajectories only, no clearance or containment check (the export checks the
  // printed meshes themselves, and needs many more poses than the proxies' check would take).
  bool check_motion = true;
  // false: every pair is measured at every pose, also those whose bounding balls are farther
  // apart than the least clearance found so far. The result is the same (the test that says so
  // sets it); true measures fewer.
  bool skip_far_pairs = true;
};

// A moving part of the shape over a run: at each sample it is turned by rotation about the design
// position of its carrying handle, then put where that handle is: x -> R (x - h0) + h.
struct PartMotion {
  std::string part, carried_by;  // the part's name; its first handle
  Eigen::Vector3d handle_at_design = Eigen::Vector3d::Zero();
  std::vector<Eigen::Quaterniond> rotation;
  std::vector<Eigen::Vector3d> handle;
  // Where a point of the part at the design pose is at sample i (of rotation and handle).
  Eigen::Vector3d At(int i, const Eigen::Vector3d& x) const { return rotation[i] * (x - handle_at_design) + handle[i]; }
  // How far the part's other handles end up from where the rigid part puts them (mm, worst over
  // the run): a part held by handles that move apart would tear.
  double handle_spread_mm = 0;
  int spread_sample = -1;
  std::string spread_handle;
};

struct Trajectory {
  std::string component;
  std::string point;                    // "rim" (a point on the rim), "contact" (on the ground)
  std::vector<Eigen::Vector3d> points;  // one per sample, mm
  bool is_closed = false;               // the input's end brings the point back to its start
};

struct DriverRun {
  int driver = -1;  // index into the template's drivers
  std::string component, role;
  std::vector<double> inputs;           // driver angle per sample, radians
  std::vector<double> spin_rates;       // per component: radians per driver radian (0: still)
  std::vector<std::vector<double>> spin_angles;  // per sample, per component: turned about its axis (rad)
  std::vector<int> moved;               // components whose pose changes with the input
  // A steering input turns its carried components rigidly about the line (pivot, pivot_axis) by
  // the input angle.
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero(), pivot_axis = Eigen::Vector3d::UnitZ();
  // Linkage parts (crank pins, bars, joint pins) and their states at each sample.
  std::vector<int> linkage_parts;
  std::vector<std::vector<ComponentState>> linkage_states;
  struct Event {
    int sample;
    std::string what;  // plain words: which constraints would not close, which bar flipped
  };
  std::vector<Event> lockups, branch_changes;
  std::vector<Trajectory> trajectories;
  std::vector<PartMotion> parts;  // with a segmentation: every moving part of the shape
  // The motion check over all samples.
  double worst_clearance_mm = 1e300;    // between unconnected parts (sample-ball distance)
  int worst_sample = -1;
  std::string worst_a, worst_b;
  double worst_containment_margin_mm = 1e300;  // of the moved inside parts, Embree (like the report)
  int worst_containment_sample = -1;
  std::string worst_contained;
};

struct SimulationResult {
  std::vector<DriverRun> runs;
  double d_gap = 0;
  double worst_clearance_mm = 1e300;
  int worst_run = -1;
  bool is_collision_free() const { return worst_clearance_mm >= d_gap; }
  bool has_lockup() const {
    for (const auto& r : runs)
      if (!r.lockups.empty()) return true;
    return false;
  }
};

// The design posed at one input of a run: positions and axes moved, scalars unchanged. For a
// run with a linkage, sample is the index of the input (the linkage's states are per sample).
Design PoseAt(const MechanismTemplate& t, const Design& d, const DriverRun& run, double input, int sample = -1);

Result<SimulationResult> SimulateMechanism(const MechanismTemplate& t, const Design& design, const TargetShape* shape,
                                           const SimulationOptions& options);

}  // namespace cogform
