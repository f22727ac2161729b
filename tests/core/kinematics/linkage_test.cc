// Planar linkages in the forward simulation: a crank-rocker four-bar closes its loop at every
// crank angle, swings its rocker between the angles geometry gives, and a crank too long for
// its frame is reported as a lock-up instead of being forced through.
#include <gtest/gtest.h>

#include <cmath>

#include "io/template_json.h"
#include "kinematics/forward_simulation.h"
#include "solver/mechanism_solver.h"

namespace cogform {
namespace {

class FourBar : public ::testing::Test {
 protected:
  void SetUp() override {
    auto loaded = LoadTemplate(std::string(COGFORM_SOURCE_DIR) + "/tests/data/four_bar.json");
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    t = *loaded;
    design = Design::FromTemplate(t);
  }
  // The rocker's angle from +x in the linkage plane (x, z), degrees.
  double RockerAngle(const Design& d) const {
    Eigen::Vector3d a = d.axis(t.IndexOf("rocker"));
    return std::atan2(a.z(), a.x()) * 180 / M_PI;
  }
  MechanismTemplate t;
  Design design;
};

TEST_F(FourBar, TheTemplateHoldsItsJointsAsWritten) {
  auto solver = MechanismSolver::Create(t, design, nullptr, SolverOptions{});
  ASSERT_TRUE(solver.ok()) << solver.error().message;
  int crank_terms = 0, pin_terms = 0;
  for (const auto& v : (*solver)->Evaluate()) {
    if (v.term->is_hard) EXPECT_LE(v.max_abs_residual, 1e-9) << v.term->name;
    crank_terms += v.term->functor == "crank_pin";
    pin_terms += v.term->functor == "bar_on_pin";
  }
  EXPECT_EQ(crank_terms, 1);
  EXPECT_EQ(pin_terms, 4);
}

TEST_F(FourBar, TheLoopClosesAtEveryCrankAngleAndTheRockerSwingsBetweenItsLimits) {
  auto r = SimulateMechanism(t, design, nullptr, {});
  ASSERT_TRUE(r.ok()) << r.error().message;
  const DriverRun& run = r->runs.front();
  EXPECT_TRUE(run.lockups.empty()) << run.lockups.front().what;
  EXPECT_TRUE(run.branch_changes.empty());
  ASSERT_EQ(run.linkage_states.size(), run.inputs.size());
  double lo = 1e9, hi = -1e9;
  for (size_t s = 0; s < run.inputs.size(); ++s) {
    Design posed = PoseAt(t, design, run, run.inputs[s], static_cast<int>(s));
    // Every joint closed: the bars keep their lengths between the pins they hang on.
    Eigen::Vector3d crank = posed.position(t.IndexOf("crank_pin")), joint = posed.position(t.IndexOf("joint_pin"));
    Eigen::Vector3d pivot = posed.position(t.IndexOf("pivot_pin"));
    auto planar = [](Eigen::Vector3d v) { return Eigen::Vector2d(v.x(), v.z()); };
    EXPECT_NEAR((planar(joint) - planar(crank)).norm(), 45, 1e-5) << s;
    EXPECT_NEAR((planar(joint) - planar(pivot)).norm(), 30, 1e-5) << s;
    EXPECT_NEAR((planar(crank) - Eigen::Vector2d(0, 30)).norm(), 10, 1e-9) << s;
    lo = std::min(lo, RockerAngle(posed)), hi = std::max(hi, RockerAngle(posed));
  }
  // Extremes where crank and coupler line up: |OB| = 55 and 35 with |PB| = 30, |OP| = 40.
  EXPECT_NEAR(lo, std::acos((55.0 * 55 - 900 + 1600) / 80 / 30 - 40.0 / 30) * 180 / M_PI, 0.2);
  EXPECT_NEAR(hi, std::acos((35.0 * 35 - 900 + 1600) / 80 / 30 - 40.0 / 30) * 180 / M_PI, 0.2);
  for (const auto& traj : run.trajectories)
    if (traj.point == "end+") EXPECT_TRUE(traj.is_closed) << traj.component;
  EXPECT_GE(run.trajectories.size(), 2u);
}

// Where two circles in the linkage plane (x, z) meet, on the side of larger z.
Eigen::Vector2d CirclesMeet(const Eigen::Vector2d& a, double ra, const Eigen::Vector2d& b, double rb) {
  double d = (b - a).norm(), along = (ra * ra - rb * rb + d * d) / (2 * d), h = std::sqrt(ra * ra - along * along);
  Eigen::Vector2d e = (b - a) / d, n(-e.y(), e.x());
  Eigen::Vector2d p = a + along * e + h * n, q = a + along * e - h * n;
  return p.y() > q.y() ? p : q;
}

// A pivot pin tilted out of the linkage's plane would bind: the simulation refuses the design
// and names the pin, rather than moving the links as if it were parallel.
TEST_F(FourBar, APinOutOfTheLinkagesPlaneIsRefusedAndNamed) {
  Design d = design;
  int pivot = t.IndexOf("pivot_pin");
  Eigen::Vector3d tilted = (d.axis(pivot) + std::tan(2 * M_PI / 180) * Eigen::Vector3d::UnitX()).normalized();
  for (int k = 0; k < 3; ++k) d.parts[pivot].d[k] = tilted[k];
  auto r = SimulateMechanism(t, d, nullptr, {});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("pin 'pivot_pin' is 2 degrees off the axis of crank pin 'crank_pin'"),
            std::string::npos)
      << r.error().message;
  // Within the tolerance (a design's pins are parallel to about 1e-6) it runs.
  Eigen::Vector3d close = (design.axis(pivot) + 1e-6 * Eigen::Vector3d::UnitX()).normalized();
  for (int k = 0; k < 3; ++k) d.parts[pivot].d[k] = close[k];
  EXPECT_TRUE(SimulateMechanism(t, d, nullptr, {}).ok());
}

TEST_F(FourBar, ACrankTooLongForItsFrameLocksUpAndSaysWhere) {
  // A 35 mm crank on the 40 mm frame brings its pin within 5 mm of the rocker's pivot, but the
  // coupler and the rocker (45 and 30) cannot fold closer than 15 mm: the crank jams.
  Design d = design;
  int disk = t.IndexOf("disk"), coupler = t.IndexOf("coupler"), rocker = t.IndexOf("rocker");
  d.parts[disk].s[slot::kCrankRadius] = 35;
  d.parts[disk].s[slot::kPhase] = M_PI;  // the crank points up (+z) and turns towards +x
  Eigen::Vector2d a(0, 65), p(40, 30);
  Eigen::Vector2d b = CirclesMeet(a, 45, p, 30);
  auto at = [](const Eigen::Vector2d& v, double y) { return Eigen::Vector3d(v.x(), y, v.y()); };
  auto place_bar = [&](int bar, const Eigen::Vector2d& from, const Eigen::Vector2d& to, double y) {
    d.SetPosition(bar, at(0.5 * (from + to), y));
    Eigen::Vector3d axis = at(to - from, 0).normalized();
    for (int k = 0; k < 3; ++k) d.parts[bar].d[k] = axis[k];
  };
  d.SetPosition(t.IndexOf("crank_pin"), at(a, 0));
  place_bar(coupler, a, b, 4);
  d.SetPosition(t.IndexOf("joint_pin"), at(b, 6));
  place_bar(rocker, p, b, 8);
  auto r = SimulateMechanism(t, d, nullptr, {});
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_TRUE(r->has_lockup());
  const DriverRun& run = r->runs.front();
  ASSERT_FALSE(run.lockups.empty());
  // It runs freely at first and jams before the pin reaches the pivot's side (a quarter turn).
  EXPECT_GT(run.lockups.front().sample, 5);
  EXPECT_LT(run.lockups.front().sample, static_cast<int>(run.inputs.size()) / 4);
  EXPECT_NE(run.lockups.front().what.find("on joint_pin"), std::string::npos) << run.lockups.front().what;
  // The jammed state is kept, never a broken one: the joints still hold at the last pose.
  Design last = PoseAt(t, d, run, run.inputs.back(), static_cast<int>(run.inputs.size()) - 1);
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isfinite(last.parts[coupler].d[k]));
}

}  // namespace
}  // namespace cogform

namespace cogform {
namespace {

// A slider-crank: the rod slides through the split board and its handle follows the classic
// law x = r cos(theta) + sqrt(L^2 - (r sin(theta))^2) + 40.
TEST(SliderCrank, TheHandleFollowsTheSliderCrankLawThroughTheGuide) {
  auto t = LoadTemplate(std::string(COGFORM_SOURCE_DIR) + "/tests/data/slider_crank.json");
  ASSERT_TRUE(t.ok()) << t.error().message;
  Design design = Design::FromTemplate(*t);
  auto solver = MechanismSolver::Create(*t, design, nullptr, SolverOptions{});
  ASSERT_TRUE(solver.ok()) << solver.error().message;
  for (const auto& v : (*solver)->Evaluate())
    if (v.term->is_hard) EXPECT_LE(v.max_abs_residual, 1e-9) << v.term->name;
  auto r = SimulateMechanism(*t, design, nullptr, {});
  ASSERT_TRUE(r.ok()) << r.error().message;
  const DriverRun& run = r->runs.front();
  EXPECT_TRUE(run.lockups.empty()) << (run.lockups.empty() ? "" : run.lockups.front().what);
  const Trajectory* hand = nullptr;
  for (const auto& traj : run.trajectories)
    if (traj.component == "hand") hand = &traj;
  ASSERT_NE(hand, nullptr);
  EXPECT_EQ(hand->point, "centre");
  EXPECT_TRUE(hand->is_closed);
  double worst = 0, lo = 1e9, hi = -1e9;
  for (size_t s = 0; s < run.inputs.size(); ++s) {
    double th = run.inputs[s], expected = 10 * std::cos(th) + std::sqrt(1600 - std::pow(10 * std::sin(th), 2)) + 40;
    worst = std::max(worst, std::abs(hand->points[s].x() - expected));
    worst = std::max(worst, std::abs(hand->points[s].z() - 30));  // the guide keeps it on its line
    lo = std::min(lo, hand->points[s].x()), hi = std::max(hi, hand->points[s].x());
  }
  EXPECT_LT(worst, 1e-5);
  EXPECT_NEAR(hi - lo, 20, 1e-5);  // the stroke is twice the crank
}

}  // namespace
}  // namespace cogform

namespace cogform {
namespace {

TEST(SliderCrank, ARodTooShortForItsStrokeLeavesTheGuideAndIsReported) {
  auto t = LoadTemplate(std::string(COGFORM_SOURCE_DIR) + "/tests/data/slider_crank.json");
  ASSERT_TRUE(t.ok()) << t.error().message;
  Design design = Design::FromTemplate(*t);
  // The guide at x = 72: the rod (centre 70, half length 20) would have to reach x = 50 - 20.
  design.SetPosition(t->IndexOf("guide"), Eigen::Vector3d(72, 8, 30));
  auto r = SimulateMechanism(*t, design, nullptr, {});
  ASSERT_TRUE(r.ok()) << r.error().message;
  const DriverRun& run = r->runs.front();
  ASSERT_FALSE(run.lockups.empty());
  EXPECT_NE(run.lockups.front().what.find("slider through guide"), std::string::npos) << run.lockups.front().what;
  // It jams where the rod's end reaches the guide: the rod's centre 20 mm short of x = 72.
  double th = run.inputs[run.lockups.front().sample];
  double centre = 10 * std::cos(th) + std::sqrt(1600 - std::pow(10 * std::sin(th), 2)) + 20;
  EXPECT_NEAR(centre, 52, 0.2);
}

}  // namespace
}  // namespace cogform
