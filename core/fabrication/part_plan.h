// Which printed parts a design becomes (paper 7.4 and Fig. 9): the body (shell, fixations and the
// components held still in it), one part per set of components that move together, and each
// moving part of a segmented shape with what it carries. Rigid sets are found from the motion
// itself: two FIXed components are fused when every pose moves them alike (a round shaft may turn
// about its own axis inside either). Where a part turns or slides on another, the joint says which
// is printed around which: the mounted part gets a bore, the shaft stays whole.
#pragma once

#include <string>
#include <vector>

#include "fabrication/component_solid.h"
#include "fabrication/fab_options.h"
#include "fabrication/motion_track.h"
#include "geometry/shape_segmentation.h"

namespace cogform {

struct PlannedPart {
  std::string name;             // "body", a shape part's name, or its first component's id
  std::vector<int> components;  // printed components fused into it
  int shape_part = -1;          // the segmentation part it carries (-1: none)
  bool is_body = false;
  MotionTrack motion;           // world from design pose (identity for the body)
  int carrier = -1;             // the component whose track the motion is (-1: the body, or a shape part's own)
};

// A cut the assembly makes because of a joint: shaft's envelope (grown by clearance, negative for
// a press fit), swept in the frame of the part printed around it.
struct JointCut {
  int shaft = -1;   // component whose envelope cuts (printed or bought)
  int part = -1;    // index into PartPlan::parts
  double clearance = 0;
  std::string why;  // "gear_a turns on axle_mid", "pinion pressed on the shaft of motor_drive"
};

struct PartPlan {
  std::vector<PlannedPart> parts;  // parts[0] is the body
  std::vector<int> part_of;        // per component: its part, -1 when not printed
  std::vector<JointCut> joints;
  std::vector<std::string> notes;  // decisions worth telling the user
};

PartPlan PlanParts(const MechanismTemplate& t, const Design& d, const std::vector<SolidPlan>& solids,
                   const MotionTracks& tracks,
                   const ShapeSegmentation* segmentation, const FabOptions& options, double d_gap);

}  // namespace cogform
