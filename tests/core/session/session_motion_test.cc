#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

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
// The motor at x = -84 mm takes the unhurried repair two rounds (the worst pose of the steered
// wheel moves as the pair is pushed apart).
TEST(KeepMotionClear, WithNoTimeLeftTheRepairMakesOneRoundAndSaysItRanOut) {
  auto count_rounds = [](const Session& s) {
    int n = 0;
    for (const auto& r : s.log()) n += r.action == "keep motion clear";
    return n;
  };
  // The case as the unhurried repair mends it: how many rounds it takes.
  int rounds_needed = 0;
  {
    auto s = OpenWithASpareMotor(-84);
    ASSERT_TRUE(s);
    MotionCheck motion = s->KeepMotionClear();
    ASSERT_TRUE(motion.clear()) << motion.verdict().message;
    EXPECT_FALSE(motion.out_of_time);
    rounds_needed = count_rounds(*s);
    std::printf("[ motion ] the repair took %d rounds\n", rounds_needed);
  }
  ASSERT_GE(rounds_needed, 2) << "the case must need more than the first round";
  auto s = OpenWithASpareMotor(-84);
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

#include <filesystem>
#include <limits>

namespace cogform {
namespace {

// TAPPING fitted into the hand with no drags: at rest every part clears the shell, but the thumb's
// tip swings 0.26 mm too near it over the cycle. The repair holds the tip deeper inside at rest
// until its whole motion stays inside, and simulate then agrees.
TEST(KeepMotionClear, APartTheMotionCarriesOutOfTheShapeIsHeldDeeperInside) {
  const std::string mesh = COGFORM_SHARED_MESHES "/hand.obj";
  if (!std::filesystem::exists(mesh)) GTEST_SKIP() << "shared meshes are not here";
  SessionOptions o = testing::WithSharedGridCache();
  o.shape.size_mm = 220;
  o.shape.up = 'z';
  auto s = Session::Open(Source("templates/tapping.json"), mesh, o);
  ASSERT_TRUE(s.ok()) << s.error().message;
  FitOptions fo;
  fo.seconds = std::numeric_limits<double>::infinity();  // counts alone bound it: the same fit every run
  FitReport r = (*s)->Fit(fo);
  ASSERT_TRUE(r.motion.has_value()) << r.message;
  const MechanismTemplate& t = (*s)->mechanism();
  ASSERT_FALSE(r.motion->held_inside.empty()) << r.message;  // the case needs the repair
  EXPECT_EQ(t.components[r.motion->held_inside[0]].id, "tip_thumb");
  EXPECT_TRUE(r.motion_clear) << r.message;
  EXPECT_TRUE(r.contained) << r.message;
  EXPECT_GT((*s)->solver().ExtraContainmentClearance(r.motion->held_inside[0]), 0);
  // An independent simulation of the state the session holds: clear, and every moved inside part
  // keeps its clearance over the whole cycle.
  SimulationOptions so;
  auto sim = SimulateMechanism(t, (*s)->design(), &(*s)->shape(), so);
  ASSERT_TRUE(sim.ok()) << sim.error().message;
  EXPECT_TRUE(JudgeMotion(*sim).clear()) << JudgeMotion(*sim).message;
  for (const auto& run : sim->runs) EXPECT_GE(run.worst_containment_margin_mm, 0) << run.worst_contained;
  EXPECT_LE((*s)->solver().MaxHardResidual(), (*s)->solver().options().hard_tolerance_mm);
}

}  // namespace
}  // namespace cogform
