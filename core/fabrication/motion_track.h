// Where every component and every moving part of the shape is over the forward simulation: one
// rigid motion per pose (world from the design pose), for every driver run and sample. The sweeps
// and the motion check of the export read them; rigid groups are found from them (part_plan.h).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "kinematics/forward_simulation.h"
#include "model/design.h"

namespace cogform {

struct MotionTrack {
  // poses[run][sample]: world from design pose.
  std::vector<std::vector<Eigen::Isometry3d>> poses;
  bool is_identity() const;
  size_t size() const;
};

// A component whose shape is round about its own axis (axles, pins, handles, boards, motors) has
// no spin of its own: the simulation leaves it unturned unless a gear train turns it, and any turn
// about its axis leaves it where it is.
bool HasFreeSpin(ComponentKind kind);

struct MotionTracks {
  std::vector<MotionTrack> components;  // per template component
  std::vector<MotionTrack> shape_parts; // per segmented part of the shape
  std::vector<std::vector<double>> run_inputs;  // per run, the driver input of each sample (rad)
  std::vector<std::string> run_names;           // "motor_drive (drive)"
};

// plate_normals: per component, the normal links turn about (their pins' axis); used for bars
// and rods, whose own axis alone does not fix their turn.
MotionTracks TracksFromSimulation(const MechanismTemplate& t, const Design& d, const SimulationResult& sim,
                                  const std::vector<Eigen::Vector3d>& plate_normals);

// The relative motion of `moving` seen from `frame` (T_frame^-1 T_moving), pose by pose.
MotionTrack Relative(const MotionTrack& frame, const MotionTrack& moving);

// The farthest any of the points moves from its design position over the track (mm).
double TrackSpread(const MotionTrack& track, const std::vector<Eigen::Vector3d>& points);
// A track that holds everything still: one run of one pose (a template without drivers).
MotionTrack StillTrack();

// How far a point at distance radius from origin moves between two poses (mm, a bound).
double PoseStep(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, const Eigen::Vector3d& origin, double radius);

}  // namespace cogform
