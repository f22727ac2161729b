#include "kinematics/motion_verdict.h"

#include <gtest/gtest.h>

namespace cogform {
namespace {

// A result of one steering run, clear unless a test breaks it.
SimulationResult ClearSteer() {
  SimulationResult r;
  r.d_gap = 0.4;
  DriverRun run;
  run.component = "motor_steer";
  run.role = "steer";
  run.worst_clearance_mm = 0.45;
  run.worst_sample = 12;
  run.worst_a = "motor_drive";
  run.worst_b = "wheel_fr";
  run.worst_containment_margin_mm = 0.2;
  run.worst_containment_sample = 3;
  run.worst_contained = "axle_steer";
  r.runs.push_back(run);
  r.worst_clearance_mm = 0.45;
  r.worst_run = 0;
  return r;
}

TEST(JudgeMotion, ClearWhenNothingFails) {
  MotionVerdict v = JudgeMotion(ClearSteer());
  EXPECT_TRUE(v.clear());
  EXPECT_TRUE(v.message.empty());
}

TEST(JudgeMotion, NamesThePairTheAmountAndTheDriverOfACollision) {
  SimulationResult r = ClearSteer();
  r.runs[0].worst_clearance_mm = r.worst_clearance_mm = -3.292;
  MotionVerdict v = JudgeMotion(r);
  EXPECT_EQ(v.kind, MotionVerdict::Kind::kCollides);
  EXPECT_EQ(v.message, "the motion brings motor_drive and wheel_fr to -3.292 mm (d_gap 0.40) during motor_steer's steer, at sample 12");
}

TEST(JudgeMotion, ATearComesFirstThenALockUpThenACollisionThenLeavingTheShape) {
  SimulationResult r = ClearSteer();
  r.runs[0].worst_containment_margin_mm = -0.5;
  EXPECT_EQ(JudgeMotion(r).kind, MotionVerdict::Kind::kLeavesTheShape);
  EXPECT_NE(JudgeMotion(r).message.find("axle_steer out of the shape: it is 0.500 mm short"), std::string::npos);
  r.runs[0].worst_clearance_mm = r.worst_clearance_mm = 0.1;
  EXPECT_EQ(JudgeMotion(r).kind, MotionVerdict::Kind::kCollides);
  r.runs[0].lockups.push_back({40, "the coupler cannot reach the rocker"});
  EXPECT_EQ(JudgeMotion(r).kind, MotionVerdict::Kind::kLocksUp);
  EXPECT_NE(JudgeMotion(r).message.find("at sample 40: the coupler cannot reach the rocker"), std::string::npos);
  PartMotion leg;
  leg.part = "leg_left";
  leg.spread_handle = "handle_knee";
  leg.spread_sample = 7;
  leg.handle_spread_mm = 2 * kPartSpreadMm;
  r.runs[0].parts.push_back(leg);
  EXPECT_EQ(JudgeMotion(r).kind, MotionVerdict::Kind::kPartTears);
  EXPECT_NE(JudgeMotion(r).message.find("leg_left's handles move apart"), std::string::npos) << JudgeMotion(r).message;
  // A spread within a micrometre is the linkage's own closure, not a tear.
  r.runs[0].parts[0].handle_spread_mm = 0.5 * kPartSpreadMm;
  EXPECT_EQ(JudgeMotion(r).kind, MotionVerdict::Kind::kLocksUp);
}

}  // namespace
}  // namespace cogform
