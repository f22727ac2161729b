// The options of an export (paper Section 7), with units, defaults and their validation. The
// design's own fabrication parameters (d_O, d_gap) come from the template or the design; these
// say how the printable geometry is made from them.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "util/result.h"

namespace cogform {

// How the printed parts go together.
enum class AssemblyMode {
  kPrintInPlace,  // parts that move together are fused into one printed part (PolyJet, resin, SLS)
  kSeparate,      // every component is its own part; mounts get press-fit bores (FDM, assembled by hand)
};

struct SplitPlane {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   // mm, in the placed shape's frame
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // the "upper" half lies on this side
  bool alignment_pins = true;                         // pins on the lower half, holes in the upper
};

struct FabOptions {
  double voxel_mm = 0;              // h of the body's grids; 0: 0.25 mm per 200 mm of the shape, at most d_O / 3
  bool solid = false;               // d_O = infinity: a solid body instead of a shell
  double chord_tolerance_mm = 0.1;  // half of how far a point of a moving part may travel between two sweep poses (the overcut)
  double backlash_mm = 0.15;        // circular backlash of a meshing pair at the pitch circle (each gear's teeth lose half)
  double press_fit_mm = 0.05;       // radial interference of a press-fit bore (kSeparate mounts, motor shafts)
  double wall_mm = 1.2;             // wall of bearing blocks, motor holders and eyes around bores
  double strut_mm = 3;              // least width of a fixation strut
  double max_strut_mm = 40;         // longest strut a fixation may take
  double adaptivity = 0.02;         // OpenVDB's mesh adaptivity (0: every voxel; 0.02 keeps volume to 0.1 %)
  double min_wall_mm = 0.6;         // walls thinner than this are reported as thin
  int check_density = 2;            // the motion check poses each part this many times as densely as the sweeps
  AssemblyMode assembly = AssemblyMode::kPrintInPlace;
  std::optional<SplitPlane> split;  // split the body for printers that cannot print an assembly in place
  std::string cache_dir;            // where the shape's distance grid and shell are kept between runs ("": none)

  // h for a shape whose longest side is longest_mm with shell thickness d_O (mm).
  double VoxelFor(double longest_mm, double d_O) const;
  // Refuses what cannot work (h > d_O / 2 would leave no shell, ...); warnings gets what may.
  Status Validate(double voxel_mm, double d_O, double d_gap, std::vector<std::string>* warnings) const;
};

// "off", "none", "x,y,z", "x,y,z:nx,ny,nz" (mm): the --split-plane of the CLI; "x,y,z" cuts
// horizontally through that point.
Result<std::optional<SplitPlane>> ParseSplitPlane(const std::string& text);

}  // namespace cogform
