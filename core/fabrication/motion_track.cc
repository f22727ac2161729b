#include "fabrication/motion_track.h"

#include <algorithm>
#include <cmath>

namespace cogform {

bool HasFreeSpin(ComponentKind k) {
  return k == ComponentKind::kAxle || k == ComponentKind::kPin || k == ComponentKind::kHandle ||
         k == ComponentKind::kSplitBoard || k == ComponentKind::kMotor;
}

bool MotionTrack::is_identity() const {
  for (const auto& run : poses)
    for (const auto& p : run)
      if ((p.matrix() - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff() > 1e-9) return false;
  return true;
}

size_t MotionTrack::size() const {
  size_t n = 0;
  for (const auto& run : poses) n += run.size();
  return n;
}

double PoseStep(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, const Eigen::Vector3d& origin, double radius) {
  Eigen::Vector3d moved = (b * origin - a * origin);
  Eigen::AngleAxisd turn(b.linear() * a.linear().transpose());
  return moved.norm() + radius * std::abs(turn.angle());
}

double TrackSpread(const MotionTrack& track, const std::vector<Eigen::Vector3d>& points) {
  double worst = 0;
  for (const auto& run : track.poses)
    for (const auto& T : run)
      for (const auto& p : points) worst = std::max(worst, (T * p - p).norm());
  return worst;
}

MotionTrack StillTrack() {
  MotionTrack t;
  t.poses = {{Eigen::Isometry3d::Identity()}};
  return t;
}

MotionTrack Relative(const MotionTrack& frame, const MotionTrack& moving) {
  MotionTrack out;
  out.poses.resize(moving.poses.size());
  for (size_t r = 0; r < moving.poses.size(); ++r)
    for (size_t s = 0; s < moving.poses[r].size(); ++s)
      out.poses[r].push_back(frame.poses[r][s].inverse() * moving.poses[r][s]);
  return out;
}

MotionTracks TracksFromSimulation(const MechanismTemplate& t, const Design& d, const SimulationResult& sim,
                                  const std::vector<Eigen::Vector3d>& plate_normals) {
  int n = static_cast<int>(t.components.size());
  MotionTracks out;
  out.components.resize(n);
  size_t parts = sim.runs.empty() ? 0 : sim.runs[0].parts.size();
  out.shape_parts.resize(parts);
  for (size_t r = 0; r < sim.runs.size(); ++r) {
    const DriverRun& run = sim.runs[r];
    out.run_inputs.push_back(run.inputs);
    out.run_names.push_back(run.component + " (" + run.role + ")");
    for (auto& tr : out.components) tr.poses.emplace_back();
    for (auto& tr : out.shape_parts) tr.poses.emplace_back();
    std::vector<char> in_linkage(n, 0);
    for (int i : run.linkage_parts) in_linkage[i] = 1;
    for (size_t s = 0; s < run.inputs.size(); ++s) {
      Design posed = PoseAt(t, d, run, run.inputs[s], run.linkage_states.empty() ? -1 : static_cast<int>(s));
      for (int i = 0; i < n; ++i) {
        Eigen::Vector3d x0 = d.position(i), d0 = d.axis(i).normalized();
        Eigen::Vector3d x1 = posed.position(i), d1 = posed.axis(i).normalized();
        Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
        if (run.role == "steer") {
          if (std::find(run.moved.begin(), run.moved.end(), i) != run.moved.end())
            R = Eigen::AngleAxisd(run.inputs[s], run.pivot_axis).toRotationMatrix();
        } else if (in_linkage[i] && IsLink(t.components[i].kind)) {
          // A link turns about its plate's normal: the angle from its design direction.
          Eigen::Vector3d nrm = plate_normals[i].normalized();
          double a = std::atan2(d0.cross(d1).dot(nrm), d0.dot(d1));
          R = Eigen::AngleAxisd(a, nrm).toRotationMatrix();
        } else if ((d1 - d0).norm() > 1e-12) {
          R = Eigen::Quaterniond::FromTwoVectors(d0, d1).toRotationMatrix();
        }
        double spin = s < run.spin_angles.size() ? run.spin_angles[s][i] : 0;
        Eigen::Matrix3d turn = R * Eigen::AngleAxisd(spin, d0).toRotationMatrix();
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.linear() = turn;
        T.translation() = x1 - turn * x0;
        out.components[i].poses.back().push_back(T);
      }
      for (size_t k = 0; k < run.parts.size() && k < parts; ++k) {
        const PartMotion& m = run.parts[k];
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.linear() = m.rotation[s].toRotationMatrix();
        T.translation() = m.handle[s] - T.linear() * m.handle_at_design;
        out.shape_parts[k].poses.back().push_back(T);
      }
    }
  }
  return out;
}

}  // namespace cogform
