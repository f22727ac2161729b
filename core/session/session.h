// One retargeting session: template + target shape + design + the log of steps. The CLI, the
// GUI and the tests all drive this one object.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "geometry/target_shape.h"
#include "io/design_reader.h"
#include "io/edit_script.h"
#include "model/design.h"
#include "solver/mechanism_solver.h"

namespace cogform {

struct StepRecord {
  std::string action;  // "drag wheel_rl", "release wheel_rl", ...
  StepReport report;
};

struct ContainmentCheck {
  bool is_ok = true;
  double min_margin_mm = 1e300;  // over inside components: -(max sample distance) - (d_O + d_gap)
  std::string worst_component;
  std::vector<std::pair<std::string, double>> margins;  // per inside component
};

struct SessionOptions {
  ShapeOptions shape;
  SolverOptions solver;
  bool has_offset = false;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // moves the placed mechanism (mm)
  std::string design_path;  // continue from a design.json written before (same shape options)
};

class Session {
 public:
  static Result<std::unique_ptr<Session>> Open(const std::string& template_path, const std::string& shape_path,
                                               const SessionOptions& options);
  static Result<std::unique_ptr<Session>> Open(MechanismTemplate t, const std::string& shape_path,
                                               const SessionOptions& options);

  const MechanismTemplate& mechanism() const { return *template_; }
  const TargetShape& shape() const { return *shape_; }
  const Design& design() const { return solver_->design(); }
  MechanismSolver& solver() { return *solver_; }
  const std::vector<StepRecord>& log() const { return log_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

  // Applies one edit; a rejected drag step is recorded and the edit goes on with the next target.
  Status Apply(const Edit& edit);
  Status ApplyAll(const std::vector<Edit>& edits);
  // A fresh solver on the same template and shape, started from design (for replays).
  Status Reset(const Design& design);

  // Containment verified with Embree's exact signed distance on a dense sample set.
  ContainmentCheck VerifyContainment() const;
  // Linear speed (mm per driver radian) of each driven wheel, through its gear train.
  std::vector<std::pair<std::string, double>> WheelSpeeds() const;
  Design initial_design() const { return initial_; }

 private:
  Session() = default;
  void Record(const std::string& action, const StepReport& r) { log_.push_back({action, r}); }
  void RoundTeeth();

  std::unique_ptr<MechanismTemplate> template_;
  std::unique_ptr<TargetShape> shape_;
  std::unique_ptr<MechanismSolver> solver_;
  SessionOptions options_;
  Design initial_;
  std::vector<StepRecord> log_;
  std::vector<std::string> warnings_;
};

// The mechanism's horizontal extent (x, y sizes) over its non-ground parts, mm.
Eigen::Vector2d MechanismFootprint(const MechanismTemplate& t);

}  // namespace cogform
