#include "kinematics/forward_simulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "io/template_json.h"

namespace cogform {
namespace {

std::string Source(const std::string& p) { return std::string(COGFORM_SOURCE_DIR) + "/" + p; }

class DrivetrainSimulation : public ::testing::Test {
 protected:
  void SetUp() override {
    auto loaded = LoadTemplate(Source("templates/drivetrain.json"));
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    t = *loaded;
    design = Design::FromTemplate(t);
  }
  int Id(const std::string& id) const { return t.IndexOf(id); }
  const DriverRun& Run(const SimulationResult& r, const std::string& role) const {
    for (const auto& run : r.runs)
      if (run.role == role) return run;
    ADD_FAILURE() << "no " << role << " run";
    return r.runs.front();
  }
  MechanismTemplate t;
  Design design;
};

TEST_F(DrivetrainSimulation, DriveSpinsFollowTheTeethExactlyAndTheRimsClose) {
  auto r = SimulateMechanism(t, design, nullptr, {});
  ASSERT_TRUE(r.ok()) << r.error().message;
  const DriverRun& drive = Run(*r, "drive");
  auto z = [&](const char* id) { return design.parts[Id(id)].s[slot::kTeeth]; };
  double expected = (-z("pinion") / z("gear_a")) * (-z("gear_b") / z("gear_rear"));
  EXPECT_DOUBLE_EQ(drive.spin_rates[Id("axle_rear")], expected);
  EXPECT_DOUBLE_EQ(drive.spin_rates[Id("wheel_rl")], expected);
  EXPECT_DOUBLE_EQ(drive.spin_rates[Id("gear_a")], -z("pinion") / z("gear_a"));
  EXPECT_DOUBLE_EQ(drive.spin_rates[Id("axle_mid")], drive.spin_rates[Id("gear_b")]);
  // The front wheels are not driven: they roll at the rear wheels' ground speed.
  double ground_speed = expected * design.parts[Id("wheel_rl")].s[slot::kRadius];
  EXPECT_NEAR(drive.spin_rates[Id("wheel_fl")] * design.parts[Id("wheel_fl")].s[slot::kRadius], ground_speed, 1e-12);
  EXPECT_EQ(drive.spin_rates[Id("motor_steer")], 0);
  EXPECT_EQ(drive.spin_rates[Id("steering")], 0);
  // One revolution of the slowest wheel: its rim point comes back.
  bool rear_closed = false;
  for (const auto& traj : drive.trajectories)
    if (traj.component == "wheel_rl") rear_closed = traj.is_closed;
  EXPECT_TRUE(rear_closed);
  EXPECT_EQ(drive.inputs.size(), 361u);
  EXPECT_NEAR(drive.inputs.back() * std::abs(expected), 2 * M_PI, 1e-9);
}

TEST_F(DrivetrainSimulation, SteeringTurnsTheFrontAxleRigidlyAboutItsShaft) {
  auto r = SimulateMechanism(t, design, nullptr, {});
  ASSERT_TRUE(r.ok()) << r.error().message;
  const DriverRun& steer = Run(*r, "steer");
  std::vector<std::string> carried;
  for (int i : steer.moved) carried.push_back(t.components[i].id);
  std::sort(carried.begin(), carried.end());
  EXPECT_EQ(carried, (std::vector<std::string>{"axle_fl", "axle_fr", "axle_steer", "steering", "wheel_fl", "wheel_fr"}));
  double max_input = *std::max_element(steer.inputs.begin(), steer.inputs.end());
  EXPECT_NEAR(max_input, 25 * M_PI / 180, 1e-12);
  Design posed = PoseAt(t, design, steer, max_input);
  int w = Id("wheel_fl");
  Eigen::Vector3d before = design.position(w) - steer.pivot, after = posed.position(w) - steer.pivot;
  EXPECT_NEAR(after.norm(), before.norm(), 1e-9);
  EXPECT_NEAR(after.z(), before.z(), 1e-9);  // a vertical shaft keeps the wheel on the ground
  double turned = std::atan2(before.x() * after.y() - before.y() * after.x(), before.x() * after.x() + before.y() * after.y());
  EXPECT_NEAR(std::abs(turned), 25 * M_PI / 180, 1e-9);
  EXPECT_NEAR(posed.axis(w).dot(design.axis(w)), std::cos(25 * M_PI / 180), 1e-9);
  // Parts that are not carried stay put.
  EXPECT_EQ(posed.position(Id("motor_steer")), design.position(Id("motor_steer")));
  for (const auto& traj : steer.trajectories) {
    EXPECT_EQ(traj.point, "contact");
    EXPECT_TRUE(traj.is_closed) << traj.component;
    for (const auto& p : traj.points) EXPECT_NEAR(p.z(), 0, 1e-9) << traj.component;  // on the ground
  }
  // The sweep starts at the resting pose, so it is never more clear than the resting pose.
  EXPECT_LE(steer.worst_clearance_mm, Run(*r, "drive").worst_clearance_mm + 1e-12);
}

TEST_F(DrivetrainSimulation, APartInTheSweptPathIsFoundWithTheSampleAndThePair) {
  auto rest = SimulateMechanism(t, design, nullptr, {});
  ASSERT_TRUE(rest.ok());
  EXPECT_GE(rest->worst_clearance_mm, rest->d_gap) << "the template itself should move freely";
  // A wide sweep, and a small drive motor parked where the left front wheel is at +80 degrees:
  // far from it at rest, in its way during the sweep.
  for (auto& d : t.drivers)
    if (d.role == "steer") d.range_lo_deg = -85, d.range_hi_deg = 85;
  auto wide = SimulateMechanism(t, design, nullptr, {});
  ASSERT_TRUE(wide.ok());
  Design posed = PoseAt(t, design, Run(*wide, "steer"), 80 * M_PI / 180);
  Design blocked = design;
  int motor = Id("motor_drive");
  blocked.SetPosition(motor, posed.position(Id("wheel_fl")));
  blocked.parts[motor].s[slot::kRadius] = 3;
  blocked.parts[motor].s[slot::kLength] = 6;
  auto r = SimulateMechanism(t, blocked, nullptr, {});
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r->is_collision_free());
  const DriverRun& hit = Run(*r, "steer");
  EXPECT_LT(hit.worst_clearance_mm, 0);
  std::set<std::string> pair = {hit.worst_a, hit.worst_b};
  EXPECT_TRUE(pair.count("motor_drive")) << hit.worst_a << " " << hit.worst_b;
  // At rest nothing touches (the drive run's clearance is the resting pose's): the motion does it.
  EXPECT_GT(Run(*r, "drive").worst_clearance_mm, 0);
  EXPECT_NE(hit.inputs[hit.worst_sample], 0);
}

// Pairs whose bounding balls are farther apart than the least clearance so far are not measured;
// every run's least clearance, its pair and its sample stay those of measuring every pair: for
// DRIVETRAIN's sweep with a motor in its way, and for the two linkage templates' cycles.
TEST(SimulationPairs, SkippingFarPairsFindsWhatMeasuringEveryPairFinds) {
  std::vector<std::pair<MechanismTemplate, Design>> cases;
  for (const char* name : {"templates/drivetrain.json", "templates/windup.json", "templates/tapping.json"}) {
    auto t = LoadTemplate(Source(name));
    ASSERT_TRUE(t.ok()) << t.error().message;
    cases.push_back({*t, Design::FromTemplate(*t)});
  }
  {  // the DRIVETRAIN motor parked in the swept path of the left front wheel (as above)
    MechanismTemplate& t = cases[0].first;
    for (auto& d : t.drivers)
      if (d.role == "steer") d.range_lo_deg = -85, d.range_hi_deg = 85;
    Design& d = cases[0].second;
    auto wide = SimulateMechanism(t, d, nullptr, {});
    ASSERT_TRUE(wide.ok());
    const DriverRun* steer = nullptr;
    for (const auto& run : wide->runs)
      if (run.role == "steer") steer = &run;
    ASSERT_NE(steer, nullptr);
    const int motor = t.IndexOf("motor_drive");
    d.SetPosition(motor, PoseAt(t, d, *steer, 80 * M_PI / 180).position(t.IndexOf("wheel_fl")));
    d.parts[motor].s[slot::kRadius] = 3;
    d.parts[motor].s[slot::kLength] = 6;
  }
  for (const auto& [t, d] : cases) {
    SCOPED_TRACE(t.name);
    SimulationOptions every;
    every.skip_far_pairs = false;
    auto full = SimulateMechanism(t, d, nullptr, every), fast = SimulateMechanism(t, d, nullptr, {});
    ASSERT_TRUE(full.ok()) << full.error().message;
    ASSERT_TRUE(fast.ok()) << fast.error().message;
    ASSERT_EQ(full->runs.size(), fast->runs.size());
    for (size_t k = 0; k < full->runs.size(); ++k) {
      const DriverRun &a = full->runs[k], &b = fast->runs[k];
      EXPECT_EQ(a.worst_clearance_mm, b.worst_clearance_mm) << a.role;
      EXPECT_EQ(a.worst_sample, b.worst_sample) << a.role;
      EXPECT_EQ(a.worst_a, b.worst_a) << a.role;
      EXPECT_EQ(a.worst_b, b.worst_b) << a.role;
    }
    EXPECT_EQ(full->worst_clearance_mm, fast->worst_clearance_mm);
    if (t.name == "DRIVETRAIN") EXPECT_LT(fast->worst_clearance_mm, 0) << "the case must collide";
  }
}

TEST_F(DrivetrainSimulation, InputsThatCannotBeSimulatedAreRefusedInPlainWords) {
  SimulationOptions few;
  few.samples = 2;
  auto r = SimulateMechanism(t, design, nullptr, few);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("--samples"), std::string::npos);
  MechanismTemplate loose = t;
  int steer_motor = Id("motor_steer");
  loose.connections.erase(std::remove_if(loose.connections.begin(), loose.connections.end(),
                                         [&](const Connection& c) { return c.a == steer_motor || c.b == steer_motor; }),
                          loose.connections.end());
  r = SimulateMechanism(loose, design, nullptr, {});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("motor_steer"), std::string::npos) << r.error().message;
}

}  // namespace
}  // namespace cogform

namespace cogform {
namespace {

TEST(RotorsSimulation, PushingTurnsThePropellersTwicePerWheelTurnInOppositeDirections) {
  auto t = LoadTemplate(std::string(COGFORM_SOURCE_DIR) + "/templates/rotors.json");
  ASSERT_TRUE(t.ok()) << t.error().message;
  auto r = SimulateMechanism(*t, Design::FromTemplate(*t), nullptr, {});
  ASSERT_TRUE(r.ok()) << r.error().message;
  const DriverRun& push = r->runs.front();
  EXPECT_EQ(push.role, "push");
  auto rate = [&](const char* id) { return push.spin_rates[t->IndexOf(id)]; };
  // 20:10, then 10:10 three times (one through the idler), then 12:12 bevels.
  EXPECT_DOUBLE_EQ(rate("gear_1a"), -2);
  EXPECT_DOUBLE_EQ(rate("gear_cross"), 2);
  // bevel_left's axis points the other way along the cross shaft.
  EXPECT_DOUBLE_EQ(rate("bevel_left"), -2);
  EXPECT_DOUBLE_EQ(rate("bevel_right"), 2);
  EXPECT_DOUBLE_EQ(rate("propeller_left"), -2);
  EXPECT_DOUBLE_EQ(rate("propeller_right"), 2);
  for (const auto& traj : push.trajectories)
    if (traj.point == "tip") EXPECT_TRUE(traj.is_closed) << traj.component;
  EXPECT_TRUE(r->is_collision_free()) << r->worst_clearance_mm;
}

}  // namespace
}  // namespace cogform
