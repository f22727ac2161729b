// The final model (paper 7.4): G = G_C u ((O u G_fix) \ G_cut), as separate printed parts with
// d_gap between them. The pipeline: plan the solids and the parts, simulate the motion, sweep
// every moving component's exclusion region in the frame of each part it cuts, place the
// fixations, then build every part's level set by CSG and mesh it.
#pragma once

#include <string>
#include <vector>

#include "fabrication/fab_grid.h"
#include "fabrication/fab_options.h"
#include "fabrication/fixation.h"
#include "fabrication/motion_track.h"
#include "fabrication/part_plan.h"
#include "fabrication/shell.h"
#include "geometry/shape_segmentation.h"
#include "geometry/target_shape.h"
#include "model/design.h"

namespace cogform {

struct FabInput {
  const MechanismTemplate* mechanism = nullptr;
  const Design* design = nullptr;
  const TargetShape* shape = nullptr;
  const ShapeSegmentation* segmentation = nullptr;  // may be null
  FabOptions options;
};

struct PrintedPart {
  std::string name;
  std::vector<int> components;  // template indices fused into it
  std::vector<std::string> component_ids;
  bool is_body = false;
  int shape_part = -1;          // the segmentation part it is (-1: none)
  double voxel_mm = 0;
  FabGrid grid;
  Mesh mesh;
  int self_intersections = -1;  // of mesh, counted when it was made (-1: not counted)
  MotionTrack motion;           // at the sweeps' poses
  MotionTrack check_motion;     // at the motion check's (denser) poses
};

struct CutawayRecord {
  std::string owner;     // the component (or shape part) swept
  std::string cuts;      // the part it is cut from
  size_t poses = 0;      // poses of the sweep after thinning
  size_t source_poses = 0;
  double chord_bound_mm = 0;
  double growth_mm = 0;  // d_gap (or the joint's clearance) and the voxel allowance
  double removed_mm3 = 0;
  // False for a sweep that never comes near the shell nor a fixation: made coarser (twice the
  // voxel), it only kept the fixations away, and is not subtracted (it would cut nothing).
  bool is_subtracted = true;
  FabGrid grid;
};

struct FabStage {
  std::string name;
  double seconds = 0;
};

struct Fabrication {
  double voxel_mm = 0, d_O = 0, d_gap = 0;
  bool solid = false;
  std::vector<PrintedPart> parts;  // parts[0] is the body (or its halves after a split)
  std::vector<CutawayRecord> cutaways;
  std::vector<Fixation> fixations;
  std::vector<JointCut> joints;
  std::vector<std::pair<int, int>> meshing;  // pairs of parts whose gears mesh (checked for interference, not d_gap)
  std::vector<std::pair<int, int>> pressed;  // pairs pressed together (in contact by design)
  ShellGrids shell;
  FabGrid fixation_grid;  // every fixation of the body, clipped to the shape (for the .vdb)
  std::vector<FabStage> stages;
  std::vector<std::string> notes;     // decisions: fused parts, bores, openings
  std::vector<std::string> warnings;  // what may not print as meant
  std::vector<std::string> run_names;
  int generation_samples = 0, check_samples = 0;  // per driver run
};

Result<Fabrication> Fabricate(const FabInput& input, const Progress& progress);

}  // namespace cogform
