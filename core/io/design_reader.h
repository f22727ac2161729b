// Reading a design.json back (written by DesignToJson) into a Design for its template, so that a
// retargeting can be continued where it stopped.
#pragma once

#include <string>

#include "io/json_field.h"

#include "model/design.h"
#include "solver/mechanism_solver.h"
#include "util/result.h"

namespace cogform {

struct LoadedDesign {
  Design design;
  std::vector<FixedScalar> fixed;  // "fixed_parameters"
  // How the shape was placed when the design was written ("shape"); coordinates are in that frame.
  bool has_placement = false;
  double scale = 1;
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
};

// The design's "axis_frame": phases (a crank's, a periapsis') measured from down about the part's
// axis (templates/FORMAT.md). A design without it was written before that frame, and its phases
// are turned into it.
constexpr const char* kAxisFrameFromDown = "down";

// Every component of the template must appear once, with its type; errors name the JSON path.
Result<LoadedDesign> ParseDesignJson(const JsonField& root, const MechanismTemplate& t);
Result<LoadedDesign> ParseDesign(const std::string& json_text, const std::string& source, const MechanismTemplate& t);
Result<LoadedDesign> LoadDesign(const std::string& path, const MechanismTemplate& t);

}  // namespace cogform
