#include "fabrication/part_plan.h"

#include <gtest/gtest.h>

#include "io/template_json.h"

namespace cogform {
namespace {

struct Planned {
  MechanismTemplate t;
  PartPlan plan;
  int PartOf(const std::string& id) const { return plan.part_of[t.IndexOf(id)]; }
  const JointCut* Joint(const std::string& shaft, const std::string& mount) const {
    for (const auto& j : plan.joints)
      if (t.components[j.shaft].id == shaft && j.part == PartOf(mount)) return &j;
    return nullptr;
  }
};

Planned PlanOf(const std::string& path, AssemblyMode mode = AssemblyMode::kPrintInPlace) {
  Planned p;
  auto t = LoadTemplate(std::string(COGFORM_SOURCE_DIR) + "/" + path);
  EXPECT_TRUE(t.ok());
  p.t = *t;
  Design d = Design::FromTemplate(p.t);
  FabOptions o;
  o.assembly = mode;
  auto solids = PlanSolids(p.t, d, o, 0.4);
  EXPECT_TRUE(solids.ok()) << (solids.ok() ? "" : solids.error().message);
  SimulationOptions so;
  so.samples = 48, so.check_motion = false;
  auto sim = SimulateMechanism(p.t, d, nullptr, so);
  EXPECT_TRUE(sim.ok()) << (sim.ok() ? "" : sim.error().message);
  std::vector<Eigen::Vector3d> normals;
  for (const auto& s : *solids) normals.push_back(s.plate_normal);
  MotionTracks tracks = TracksFromSimulation(p.t, d, *sim, normals);
  p.plan = PlanParts(p.t, d, *solids, tracks, nullptr, o, 0.4);
  return p;
}

TEST(PartPlan, TheWindupsPartsFollowItsMotion) {
  Planned p = PlanOf("templates/windup.json");
  // A crank pin is pressed in its disk, which turns with the crank axle.
  EXPECT_EQ(p.PartOf("crank_pin_l"), p.PartOf("disk_l"));
  EXPECT_EQ(p.PartOf("disk_l"), p.PartOf("crank_axle"));
  EXPECT_EQ(p.PartOf("disk_r"), p.PartOf("crank_axle"));
  // Doubled thighs move as one, and carry the knee pin they share.
  EXPECT_EQ(p.PartOf("thigh_front_l"), p.PartOf("thigh_back_l"));
  EXPECT_EQ(p.PartOf("knee_l"), p.PartOf("thigh_front_l"));
  EXPECT_NE(p.PartOf("shin_front_l"), p.PartOf("thigh_front_l"));
  // Pivots fixed in the frame are the body's; what swings on them gets a bore.
  EXPECT_EQ(p.PartOf("shoulder_l"), 0);
  EXPECT_EQ(p.PartOf("hip_board"), 0);
  const JointCut* rocker = p.Joint("shoulder_l", "rocker_mid_l");
  ASSERT_NE(rocker, nullptr);
  EXPECT_EQ(rocker->clearance, 0.4);
  const JointCut* shin = p.Joint("knee_l", "shin_front_l");
  ASSERT_NE(shin, nullptr);
  EXPECT_NE(shin->why.find("turns on"), std::string::npos);
  // The thigh turns on the crank pin; the pin is not cut by it.
  EXPECT_NE(p.Joint("crank_pin_l", "thigh_front_l"), nullptr);
  EXPECT_EQ(p.Joint("thigh_front_l", "crank_pin_l"), nullptr);
  // A handle goes with its link.
  EXPECT_EQ(p.PartOf("hand_front_elbow_l"), p.PartOf("rocker_front_l"));
}

TEST(PartPlan, AStubAxleStaysInItsSteeringAndTheWheelTurnsOnIt) {
  Planned p = PlanOf("templates/drivetrain.json");
  EXPECT_EQ(p.PartOf("axle_fl"), p.PartOf("steering"));
  EXPECT_NE(p.PartOf("wheel_fl"), p.PartOf("axle_fl"));
  const JointCut* wheel = p.Joint("axle_fl", "wheel_fl");
  ASSERT_NE(wheel, nullptr);
  EXPECT_EQ(wheel->clearance, 0.4);
  // The rear axle turns with its wheels and gear.
  EXPECT_EQ(p.PartOf("wheel_rl"), p.PartOf("axle_rear"));
  EXPECT_EQ(p.PartOf("gear_rear"), p.PartOf("axle_rear"));
  // Bought: motors and their shafts; the pinion is pressed on the shaft.
  EXPECT_EQ(p.PartOf("motor_drive"), -1);
  EXPECT_EQ(p.PartOf("axle_motor"), -1);
  const JointCut* pinion = p.Joint("axle_motor", "pinion");
  ASSERT_NE(pinion, nullptr);
  EXPECT_LT(pinion->clearance, 0);
}

TEST(PartPlan, SeparatePartsArePressedTogether) {
  Planned p = PlanOf("templates/drivetrain.json", AssemblyMode::kSeparate);
  EXPECT_NE(p.PartOf("wheel_rl"), p.PartOf("axle_rear"));
  const JointCut* wheel = p.Joint("axle_rear", "wheel_rl");
  ASSERT_NE(wheel, nullptr);
  EXPECT_LT(wheel->clearance, 0);
  EXPECT_NE(wheel->why.find("pressed on axle_rear"), std::string::npos);
}

}  // namespace
}  // namespace cogform
