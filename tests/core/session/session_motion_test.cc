#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "geometry/mesh.h"
#include "io/mesh_io.h"
#include "kinematics/motion_verdict.h"
#include "session/session.h"
#include "support/grid_cache.h"
#include "support/scratch.h"
#include "support/shapes.h"

namespace cogform {
namespace {

std::string Source(const std::string& p) { return std::string(COGFORM_SOURCE_DIR) + "/" + p; }

// DRIVETRAIN with one more motor standing free in front of the right front wheel (at x = -82 mm,
// 1 mm in front): at rest every pair keeps d_gap, so the solver is content, but steering swings
// the wheel into it.
std::string DrivetrainWithAMotorInTheSteeringSweep(double x = -82) {
  std::ifstream in(Source("templates/drivetrain.json"));
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string anchor = "\"components\": [";
  text.insert(text.find(anchor) + anchor.size(),
              "\n    {\"id\": \"motor_spare\", \"type\": \"motor\", \"position\": [" + std::to_string(x) +
                  ", 35, 20], \"axis\": [0, 1, 0],"
              " \"radius\": 6, \"length\": 10, \"bounds\": {\"radius\": [6, 6], \"length\": [10, 10]}},");
  std::string path = testing::ScratchPath("drivetrain_spare_motor" + std::to_string(static_cast<int>(-x)) + ".json");
  std::ofstream(path) << text;
  return path;
}

// That DRIVETRAIN in a roomy box, solved once: valid at rest.
std::unique_ptr<Session> OpenWithASpareMotor(double x) {
  std::string shape = testing::ScratchPath("roomy_box.obj");
  EXPECT_TRUE(WriteObj(testing::MakeBox({-120, -70, 0}, {120, 70, 110}), shape).ok());
  SessionOptions o = testing::WithSharedGridCache();
  o.shape.yaw_deg = 0;
  auto s = Session::Open(DrivetrainWithAMotorInTheSteeringSweep(x), shape, o);
  EXPECT_TRUE(s.ok()) << s.error().message;
  if (!s.ok()) return nullptr;
  EXPECT_TRUE((*s)->Apply({Edit::Kind::kSolve}).ok());
  return std::move(*s);
}

TEST(KeepMotionClear, AMotorTheSteeringSweepHitsIsHeldApartUntilTheSweepClearsIt) {
  auto s = OpenWithASpareMotor(-82);
  ASSERT_TRUE(s);
  Session& session = *s;
  const MechanismTemplate& t = session.mechanism();
  const int spare = t.IndexOf("motor_spare"), wheel = t.IndexOf("wheel_fr");
  ASSERT_LE(session.solver().MaxHardResidual(), session.solver().options().hard_tolerance_mm);

  // What the solver let through: valid at rest, but the steering sweep collides.
  SimulationOptions so;
  auto before = SimulateMechanism(t, session.design(), &session.shape(), so);
  ASSERT_TRUE(before.ok()) << before.error().message;
  MotionVerdict was = JudgeMotion(*before);
  ASSERT_EQ(was.kind, MotionVerdict::Kind::kCollides) << was.message;
  EXPECT_NE(was.message.find("motor_spare"), std::string::npos) << was.message;
  EXPECT_NE(was.message.find("motor_steer's steer"), std::string::npos) << was.message;

  MotionCheck motion = session.KeepMotionClear();
  ASSERT_TRUE(motion.simulation) << motion.error;
  EXPECT_TRUE(motion.clear()) << motion.verdict().message;
  ASSERT_FALSE(motion.held_apart.empty());
  auto [a, b] = motion.held_apart[0];
  EXPECT_TRUE((a == spare && b == wheel) || (a == wheel && b == spare)) << t.components[a].id << ", " << t.components[b].id;
  EXPECT_GT(session.solver().ExtraCollisionGap(spare, wheel), 0);
  // The session holds the mended design: valid, and simulated again from scratch it clears d_gap.
  EXPECT_LE(session.solver().MaxHardResidual(), session.solver().options().hard_tolerance_mm);
  EXPECT_TRUE(session.VerifyContainment().is_ok);
  auto after = SimulateMechanism(t, session.design(), &session.shape(), so);
  ASSERT_TRUE(after.ok());
  EXPECT_TRUE(JudgeMotion(*after).clear()) << JudgeMotion(*after).message;
  EXPECT_GE(after->worst_clearance_mm, after->d_gap);
  EXPECT_NE(session.log().back().report.message.find("held apart for their motion"), std::string::npos);
}

// The same motor farther out, well clear of the wheel at rest: holding the pair d_gap plus what
// the sweep lacked apart changed nothing (they were already farther apart than that), so the rest
// clearance must grow by what the sweep lacked.
TEST(KeepMotionClear, APairWellClearAtRestIsPushedFartherByWhatItsSweepLacks) {
  auto s = OpenWithASpareMotor(-88);
  ASSERT_TRUE(s);
  Session& session = *s;
  const MechanismTemplate& t = session.mechanism();
  const int spare = t.IndexOf("motor_spare"), wheel = t.IndexOf("wheel_fr");
  auto before = SimulateMechanism(t, session.design(), &session.shape(), SimulationOptions{});
  ASSERT_TRUE(before.ok()) << before.error().message;
  ASSERT_EQ(JudgeMotion(*before).kind, MotionVerdict::Kind::kCollides) << JudgeMotion(*before).message;
  const double lacked = before->d_gap - before->worst_clearance_mm, rest = session.solver().CollisionSlack(spare, wheel);
  std::printf("[ motion ] rest slack %.3f mm, the sweep lacks %.3f mm\n", rest, lacked);
  ASSERT_GT(rest, lacked + 0.1) << "the case must be one where d_gap plus what was lacked is already met at rest";

  MotionCheck motion = session.KeepMotionClear();
  ASSERT_TRUE(motion.simulation) << motion.error;
  EXPECT_TRUE(motion.clear()) << motion.verdict().message;
  EXPECT_GT(session.solver().ExtraCollisionGap(spare, wheel), rest);
  EXPECT_LE(session.solver().MaxHardResidual(), session.solver().options().hard_tolerance_mm);
  auto after = SimulateMechanism(t, session.design(), &session.shape(), SimulationOptions{});
  ASSERT_TRUE(after.ok());
  EXPECT_GE(after->worst_clearance_mm, after->d_gap);
}

// At x = -86 mm one projection onto the whole wider gap stalls in a strained pose of the
// steering (Ceres ends at cost 1e-3, off the constraints): the gap then widens a millimetre at a
// time, and the sweep clears.
TEST(KeepMotionClear, AGapTooWideToProjectAtOnceWidensStepByStep) {
  auto s = OpenWithASpareMotor(-86);
  ASSERT_TRUE(s);
  Session& session = *s;
  auto before = SimulateMechanism(session.mechanism(), session.design(), &session.shape(), SimulationOptions{});
  ASSERT_TRUE(before.ok()) << before.error().message;
  ASSERT_EQ(JudgeMotion(*before).kind, MotionVerdict::Kind::kCollides) << JudgeMotion(*before).message;
  MotionCheck motion = session.KeepMotionClear();
  ASSERT_TRUE(motion.simulation) << motion.error;
  EXPECT_TRUE(motion.clear()) << motion.verdict().message;
  EXPECT_LE(session.solver().MaxHardResidual(), session.solver().options().hard_tolerance_mm);
  EXPECT_TRUE(session.VerifyContainment().is_ok);
}

// With no time for it, the repair makes its first round only, and says when that was not enough.
// The motor at x = -91.5 mm takes the unhurried repair three rounds (the worst pose of the steered
// wheel moves as the pair is pushed apart). Which positions need more than one depends on the
// solver's path: at -84 it took two with a 3 mm broad-phase margin and takes one with 1.5.
TEST(KeepMotionClear, WithNoTimeLeftTheRepairMakesOneRoundAndSaysItRanOut) {
  auto count_rounds = [](const Session& s) {
    int n = 0;
    for (const auto& r : s.log()) n += r.action == "keep motion clear";
    return n;
  };
  // The case as the unhurried repair mends it: how many rounds it takes.
  int rounds_needed = 0;
  {
    auto s = OpenWithASpareMotor(-91.5);
    ASSERT_TRUE(s);
    MotionCheck motion = s->KeepMotionClear();
    ASSERT_TRUE(motion.clear()) << motion.verdict().message;
    EXPECT_FALSE(motion.out_of_time);
    rounds_needed = count_rounds(*s);
    std::printf("[ motion ] the repair took %d rounds\n", rounds_needed);
  }
  ASSERT_GE(rounds_needed, 2) << "the case must need more than the first round";
  auto s = OpenWithASpareMotor(-91.5);
  ASSERT_TRUE(s);
  MotionCheck motion = s->KeepMotionClear(0);
  EXPECT_EQ(count_rounds(*s), 1);
  ASSERT_TRUE(motion.simulation) << motion.error;
  EXPECT_FALSE(motion.clear());
  EXPECT_TRUE(motion.out_of_time);
  // What the one round did stands: valid, and the pair is held farther apart than before.
  EXPECT_LE(s->solver().MaxHardResidual(), s->solver().options().hard_tolerance_mm);
  EXPECT_EQ(motion.held_apart.size(), 1u);
}

}  // namespace
}  // namespace cogform

namespace cogform {
namespace {

// The four-bar of tests/data with every part inside, in a box whose right wall the parts clear by
// 1 mm at rest: the joint of the coupler and the rocker swings 2.8 mm farther right over the
// crank's turn (x = 43.75 to 46.56, worked out from the linkage's circles), so the motion carries
// them out. Its crank axle is cut to a 3 mm stub and the links move 2 mm farther from the disk:
// in tests/data the axle reaches through the coupler's layer, which the linkage tests do not mind
// but a collision check does.
TEST(KeepMotionClear, APartTheMotionCarriesOutOfTheShapeIsHeldDeeperInside) {
  std::ifstream in(Source("tests/data/four_bar.json"));
  nlohmann::json j = nlohmann::json::parse(in);
  for (auto& c : j["components"]) {
    c["inside"] = true;
    if (c["id"] == "crank_axle") c["length"] = 3, c["bounds"]["length"] = {3, 3};
    if (c["type"] == "bar" || (c["type"] == "pin" && c["id"] != "crank_pin")) c["position"][1] = c["position"][1].get<double>() + 2;
  }
  // The pins of one planar linkage stay parallel (held, the linkage could tilt out of its plane).
  for (const char* pin : {"joint_pin", "pivot_pin"})
    j["connections"].push_back({{"type", "PARALLEL"}, {"a", pin}, {"b", "crank_pin"}});
  const std::string mechanism = testing::ScratchPath("four_bar_inside.json");
  std::ofstream(mechanism) << j.dump(1);
  // The session centres the mechanism in the box; offset it so that its rightmost part clears the
  // right wall by 1 mm more than d_O + d_gap and the solver's safety, with room on the other sides.
  const std::string roomy = testing::ScratchPath("four_bar_roomy.obj");
  ASSERT_TRUE(WriteObj(testing::MakeBox({-100, -40, 0}, {100, 40, 100}), roomy).ok());
  SessionOptions o = testing::WithSharedGridCache();
  o.shape.yaw_deg = 0;
  double rightmost = -1e300, leftmost = 1e300;
  {
    auto centred = Session::Open(mechanism, roomy, o);
    ASSERT_TRUE(centred.ok()) << centred.error().message;
    const MechanismTemplate& t = (*centred)->mechanism();
    for (size_t i = 0; i < t.components.size(); ++i) {
      const ComponentState& q = (*centred)->design().parts[i];
      double r, h;
      ProxyDimensions(t.components[i].kind, q.s, &r, &h);
      const bool capsule = KindInfo(t.components[i].kind).proxy == ProxyShape::kCapsule;
      const double reach = h * std::abs(q.d[0]) + r * (capsule ? 1 : std::sqrt(std::max(0.0, 1 - q.d[0] * q.d[0])));
      rightmost = std::max(rightmost, q.x[0] + reach);
      leftmost = std::min(leftmost, q.x[0] - reach);
    }
  }
  const double wall = 0.5 * (rightmost - leftmost) + 15, clearance = 1.2 + 0.4 + SolverOptions{}.containment_safety_mm;
  o.has_offset = true;
  o.offset = Eigen::Vector3d(wall - clearance - 1 - rightmost, 0, 0);
  const std::string shape = testing::ScratchPath("four_bar_box.obj");
  ASSERT_TRUE(WriteObj(testing::MakeBox({-wall, -40, 0}, {wall, 40, 100}), shape).ok());
  auto s = Session::Open(mechanism, shape, o);
  ASSERT_TRUE(s.ok()) << s.error().message;
  Session& session = **s;
  ASSERT_TRUE(session.Apply({Edit::Kind::kSolve}).ok());
  ASSERT_TRUE(session.VerifyContainment().is_ok) << "the case must fit at rest: " << session.VerifyContainment().worst_component << " " << session.VerifyContainment().min_margin_mm << " " << session.log().back().report.message;
  const MechanismTemplate& t = session.mechanism();
  auto before = SimulateMechanism(t, session.design(), &session.shape(), SimulationOptions{});
  ASSERT_TRUE(before.ok()) << before.error().message;
  ASSERT_EQ(JudgeMotion(*before).kind, MotionVerdict::Kind::kLeavesTheShape) << JudgeMotion(*before).message;

  MotionCheck motion = session.KeepMotionClear();
  ASSERT_TRUE(motion.simulation) << motion.error;
  ASSERT_FALSE(motion.held_inside.empty());
  const std::string held = t.components[motion.held_inside[0]].id;
  EXPECT_TRUE(held == "coupler" || held == "rocker") << held;  // the two links that end at the joint
  EXPECT_TRUE(motion.clear()) << motion.verdict().message;
  EXPECT_GT(session.solver().ExtraContainmentClearance(motion.held_inside[0]), 0);
  EXPECT_TRUE(session.VerifyContainment().is_ok);
  EXPECT_LE(session.solver().MaxHardResidual(), session.solver().options().hard_tolerance_mm);
  // An independent simulation of the state the session holds: clear, and every moved inside part
  // keeps its clearance over the whole cycle.
  auto after = SimulateMechanism(t, session.design(), &session.shape(), SimulationOptions{});
  ASSERT_TRUE(after.ok()) << after.error().message;
  EXPECT_TRUE(JudgeMotion(*after).clear()) << JudgeMotion(*after).message;
  for (const auto& run : after->runs) EXPECT_GE(run.worst_containment_margin_mm, 0) << run.worst_contained;
  EXPECT_NE(session.log().back().report.message.find("held deeper inside for its motion"), std::string::npos)
      << session.log().back().report.message;
}

}  // namespace
}  // namespace cogform
