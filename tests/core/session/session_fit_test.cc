// The automatic fit (Session::Fit) and the placements it searches over.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "io/mesh_io.h"
#include "io/template_json.h"
#include "session/placement.h"
#include "session/session.h"
#include "support/shapes.h"
#include "support/scratch.h"
#include "support/grid_cache.h"

namespace cogform {
namespace {

std::string Source(const std::string& p) { return std::string(COGFORM_SOURCE_DIR) + "/" + p; }

// A body on two thin legs, like a table or a cow seen from the side: 200 mm long, 90 wide, 130
// high, its underside 42 mm above the ground. The template's own start (wheels of radius 20)
// leaves its gears below the body, and wheels capped at 32 mm could not lift them into it.
std::string BodyOnLegs() {
  std::string path = testing::ScratchPath("body_on_legs.obj");
  std::vector<Eigen::Vector2d> side = {{-100, 0}, {-92, 0}, {-92, 42}, {92, 42}, {92, 0}, {100, 0}, {100, 42},
                                       {100, 130}, {-100, 130}, {-100, 42}};
  Mesh m = testing::MakePrism(side, 45);
  EXPECT_GT(SignedVolume(m), 0);
  EXPECT_TRUE(WriteObj(m, path).ok());
  return path;
}

double WorstHard(const Session& s) { return s.solver().MaxHardResidual(); }

TEST(SessionFit, LiftsTheDrivetrainIntoABodyAboveTheGroundThatOneSolveMisses) {
  const std::string shape = BodyOnLegs();
  SessionOptions o = testing::WithSharedGridCache();
  o.shape.yaw_deg = 0;
  // One local solve from the template's start: valid, but the gears stay under the body.
  auto once = Session::Open(Source("templates/drivetrain.json"), shape, o);
  ASSERT_TRUE(once.ok()) << once.error().message;
  ASSERT_TRUE((*once)->Apply({Edit::Kind::kSolve}).ok());
  EXPECT_FALSE((*once)->VerifyContainment().is_ok);

  auto s = Session::Open(Source("templates/drivetrain.json"), shape, o);
  ASSERT_TRUE(s.ok()) << s.error().message;
  Session& session = **s;
  std::vector<std::string> stages;
  FitOptions fo;
  fo.seconds = std::numeric_limits<double>::infinity();  // counts alone bound it: the same fit every run
  fo.progress = [&](const std::string& stage, double fraction) {
    EXPECT_GE(fraction, 0);
    EXPECT_LE(fraction, 1);
    stages.push_back(stage);
    return true;
  };
  FitReport r = session.Fit(fo);
  for (const auto& a : r.attempts)
    std::printf("  %s: %s%s, margin %.3f at %s %s\n", a.placement.Describe().c_str(), a.valid ? "valid" : "not valid",
                a.contained ? ", contained" : "", a.margin_mm, a.worst.c_str(), a.note.c_str());
  std::printf("%s (%.1f s)\n", r.message.c_str(), r.seconds);
  for (const auto& step : session.log()) std::printf("  log: %s: %s\n", step.action.c_str(), step.report.message.c_str());
  EXPECT_GT(r.screened, 20);
  ASSERT_GE(r.chosen, 0) << r.message;
  EXPECT_TRUE(r.contained) << r.message;
  EXPECT_TRUE(r.whole_teeth) << r.message;
  EXPECT_FALSE(r.cancelled);
  EXPECT_NE(r.message.find("fitted at"), std::string::npos) << r.message;
  EXPECT_FALSE(stages.empty());
  // The session holds what the report says: valid, contained, whole teeth, and wheels grown past
  // the template's 32 mm floor of the cap (45% of the 130 mm height) to reach the body.
  EXPECT_LE(WorstHard(session), session.solver().options().hard_tolerance_mm);
  ContainmentCheck check = session.VerifyContainment();
  EXPECT_TRUE(check.is_ok) << check.worst_component << " " << check.min_margin_mm;
  const MechanismTemplate& t = session.mechanism();
  for (size_t i = 0; i < t.components.size(); ++i) {
    if (IsGear(t.components[i].kind)) {
      double z = session.design().parts[i].s[slot::kTeeth];
      EXPECT_NEAR(z, std::round(z), 1e-6) << t.components[i].id;
    }
    if (t.components[i].kind == ComponentKind::kWheel) {
      EXPECT_GT(session.design().parts[i].s[slot::kRadius], 32) << t.components[i].id;
      EXPECT_LE(session.design().parts[i].s[slot::kRadius], 58.5 + 1e-9) << t.components[i].id;
    }
  }
  // Attempts are listed best first: the chosen one is contained, the ones after it rank lower.
  ASSERT_LT(r.chosen, static_cast<int>(r.attempts.size()));
  EXPECT_TRUE(r.attempts[r.chosen].contained);
}

TEST(SessionFit, CancelledAtOnceItKeepsAValidStateAndSaysSo) {
  auto s = Session::Open(Source("templates/drivetrain.json"), BodyOnLegs(), testing::WithSharedGridCache());
  ASSERT_TRUE(s.ok()) << s.error().message;
  FitOptions fo;
  fo.progress = [](const std::string&, double) { return false; };
  FitReport r = (*s)->Fit(fo);
  EXPECT_TRUE(r.cancelled);
  EXPECT_NE(r.message.find("cancelled"), std::string::npos) << r.message;
  EXPECT_LE(WorstHard(**s), (*s)->solver().options().hard_tolerance_mm);
}

TEST(SessionFit, ATimedFitRoundsWithinItsDeadlineAndLeavesLaterEditsUnbounded) {
  auto s = Session::Open(Source("templates/drivetrain.json"), BodyOnLegs(), testing::WithSharedGridCache());
  ASSERT_TRUE(s.ok()) << s.error().message;
  FitOptions fo;
  fo.seconds = 0.2;  // spent before the rounding starts: its solves end at once
  FitReport r = (*s)->Fit(fo);
  ASSERT_GE(r.chosen, 0) << r.message;
  EXPECT_LE(WorstHard(**s), (*s)->solver().options().hard_tolerance_mm);
  // Past the deadline the rounding stops at its first valid combination, where it solves six
  // without one. Which is first valid depends on how far the fit's cut-short solves got.
  bool rounded = false;
  for (const auto& step : (*s)->log())
    if (step.action == "round teeth" && step.report.message.rfind("whole teeth:", 0) == 0) {
      rounded = true;
      const std::string& m = step.report.message;
      const size_t open = m.rfind(" (");
      ASSERT_NE(open, std::string::npos) << m;
      EXPECT_LT(std::stoi(m.substr(open + 2)), 6) << m;
    }
  EXPECT_TRUE(rounded);
  // The deadline was the fit's: a drag or a release after it solves as long as it needs.
  EXPECT_FALSE(std::isfinite((*s)->solver().solve_deadline()));
}

TEST(SessionFit, WhenNothingFitsTheReportNamesThePartAndWhatHoldsIt) {
  // The drivetrain cannot fit a 60 mm sphere: the report says which part is short and which
  // parameters sit at their bounds, in the template's terms.
  std::string path = testing::ScratchPath("small_ball.obj");
  ASSERT_TRUE(WriteObj(testing::MakeSphere(30, 3), path).ok());
  auto s = Session::Open(Source("templates/drivetrain.json"), path, testing::WithSharedGridCache());
  ASSERT_TRUE(s.ok()) << s.error().message;
  FitOptions fo;
  fo.solved = 3;
  fo.seconds = std::numeric_limits<double>::infinity();
  FitReport r = (*s)->Fit(fo);
  EXPECT_FALSE(r.contained);
  EXPECT_NE(r.message.find("no placement fits inside the shape"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("short of clearance"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find(".bounds."), std::string::npos) << r.message;
  EXPECT_LE(WorstHard(**s), (*s)->solver().options().hard_tolerance_mm);
}

TEST(Placement, TurningAndShiftingKeepsEveryHardConstraintAndScalingKeepsWheelsOnTheGround) {
  auto t = LoadTemplate(Source("templates/drivetrain.json"));
  ASSERT_TRUE(t.ok()) << t.error().message;
  ASSERT_TRUE(ResolveShapeBounds(&*t, Eigen::Vector3d(200, 90, 120)).ok());
  Design d = Design::FromTemplate(*t);
  Eigen::Vector3d pivot = PlacementPivot(*t, d);
  EXPECT_DOUBLE_EQ(pivot.z(), 0);  // grounded: on the ground plane
  Placement turn;
  turn.yaw_deg = 180;
  turn.shift = Eigen::Vector3d(12, -5, 0);
  auto rigid = MechanismSolver::Create(*t, PlaceDesign(*t, d, pivot, turn), nullptr, SolverOptions{});
  ASSERT_TRUE(rigid.ok()) << rigid.error().message;
  std::vector<Violation> violated;
  EXPECT_LE((*rigid)->MaxHardResidual(&violated), 1e-6) << Describe(violated, 1);

  Placement grow;
  grow.scale = 1.5;
  Design big = PlaceDesign(*t, d, pivot, grow);
  for (size_t i = 0; i < t->components.size(); ++i) {
    const auto& c = t->components[i];
    for (int k = 0; k < kScalarCount; ++k) {
      EXPECT_GE(big.parts[i].s[k], c.bounds[k].lo) << c.id;
      EXPECT_LE(big.parts[i].s[k], c.bounds[k].hi) << c.id;
    }
    if (c.kind == ComponentKind::kWheel) EXPECT_NEAR(big.parts[i].x[2], big.parts[i].s[slot::kRadius], 1e-9) << c.id;
    if (IsGear(c.kind)) {  // the module scaled within its bounds, the teeth (and ratios) kept
      EXPECT_NEAR(big.parts[i].s[slot::kRadius], big.parts[i].s[slot::kModule] * big.parts[i].s[slot::kTeeth] / 2, 1e-9) << c.id;
      EXPECT_FALSE(c.bounds[slot::kModule].is_fixed()) << c.id;
      EXPECT_NEAR(big.parts[i].s[slot::kModule], 1.5, 1e-9) << c.id;
      EXPECT_NEAR(big.parts[i].s[slot::kTeeth], d.parts[i].s[slot::kTeeth], 1e-9) << c.id;
    }
  }
  // Past the module's bound (1.5 mm), the teeth make up the rest of the pitch radius.
  grow.scale = 2;
  Design bigger = PlaceDesign(*t, d, pivot, grow);
  for (size_t i = 0; i < t->components.size(); ++i) {
    if (!IsGear(t->components[i].kind)) continue;
    const double* s = bigger.parts[i].s;
    EXPECT_NEAR(s[slot::kModule], 1.5, 1e-9) << t->components[i].id;
    EXPECT_NEAR(s[slot::kRadius], 2 * d.parts[i].s[slot::kRadius], 1e-9) << t->components[i].id;
    EXPECT_NEAR(s[slot::kTeeth], 2 * s[slot::kRadius] / 1.5, 1e-9) << t->components[i].id;
  }
}

TEST(Placement, CandidatesStayOnTheGroundAndNeverOutgrowTheShape) {
  auto t = LoadTemplate(Source("templates/drivetrain.json"));
  ASSERT_TRUE(t.ok()) << t.error().message;
  Design d = Design::FromTemplate(*t);
  Box3 shape;
  shape.Extend({-100, -45, 0});
  shape.Extend({100, 45, 100});
  auto all = CandidatePlacements(*t, d, shape);
  ASSERT_FALSE(all.empty());
  bool scaled_down = false, scaled_up = false;
  for (const auto& p : all) {
    EXPECT_EQ(p.shift.z(), 0) << p.Describe();
    scaled_down |= p.scale < 1;
    scaled_up |= p.scale > 1;
    EXPECT_LE(p.scale, 3.2);
  }
  EXPECT_TRUE(scaled_down);
  EXPECT_TRUE(scaled_up);
  // A shape just the size of the mechanism's inside parts admits no larger scale.
  Box3 tight;
  tight.Extend({-70, -30, 0});
  tight.Extend({70, 30, 50});
  for (const auto& p : CandidatePlacements(*t, d, tight)) EXPECT_LE(p.scale, 1.0) << p.Describe();
}


// TAPPING and WIND-UP scale as one (a `proportional` group over their sizes): a placement at any
// scale of the group's range keeps every ratio and projects onto the constraints, and the fit
// offers no scale beyond the range.
TEST(Placement, AProportionalMechanismScalesAsOneWithinItsRange) {
  for (const char* name : {"templates/tapping.json", "templates/windup.json"}) {
    SCOPED_TRACE(name);
    auto t = LoadTemplate(Source(name));
    ASSERT_TRUE(t.ok()) << t.error().message;
    auto [lo, hi] = ProportionalScaleRange(*t);
    EXPECT_NEAR(lo, 0.6, 1e-6);
    EXPECT_NEAR(hi, 2.5, 1e-6);
    Design d = Design::FromTemplate(*t);
    const Eigen::Vector3d pivot = PlacementPivot(*t, d);
    for (double scale : {0.6, 1.6}) {
      Placement p;
      p.scale = scale;
      auto solver = MechanismSolver::Create(*t, PlaceDesign(*t, d, pivot, p), nullptr, SolverOptions{});
      ASSERT_TRUE(solver.ok()) << solver.error().message;
      StepReport r = (*solver)->Project();
      ASSERT_TRUE(r.accepted()) << scale << ": " << Describe(r.violated, 3);
      // One factor for every member, near the placement's (the projection may move it a little).
      const Design& solved = (*solver)->design();
      for (const auto& f : t->functionals) {
        if (f.type != FunctionalType::kProportional) continue;
        const double factor = solved.parts[f.parts[0]].s[f.slots[0]] / f.values[0];
        EXPECT_NEAR(factor, scale, 0.01 * scale);
        for (size_t k = 0; k < f.parts.size(); ++k)
          EXPECT_NEAR(solved.parts[f.parts[k]].s[f.slots[k]] / f.values[k], factor, 1e-6) << t->components[f.parts[k]].id;
      }
    }
    Box3 roomy;  // large enough for any scale
    roomy.Extend({-1000, -1000, -1000});
    roomy.Extend({1000, 1000, 1000});
    bool shrunk = false;
    for (const auto& p : CandidatePlacements(*t, d, roomy)) {
      EXPECT_GE(p.scale, 0.6 - 1e-9) << p.Describe();
      EXPECT_LE(p.scale, 2.5 + 1e-9) << p.Describe();
      shrunk |= p.scale < 1;
    }
    EXPECT_TRUE(shrunk);
  }
}

// A placement turns the whole mechanism about the vertical, and a phase is measured from down about
// the part's axis, so a turned linkage is as valid as the template: its crank pins and elliptic
// gears' periapses turn with it, with no projection needed (before the axis frame was taken from
// down, a turned WIND-UP or TAPPING could not be projected at all).
TEST(Placement, ATurnedLinkageIsAsValidAsTheTemplate) {
  for (const char* name : {"templates/tapping.json", "templates/windup.json", "tests/data/four_bar.json"}) {
    SCOPED_TRACE(name);
    auto t = LoadTemplate(Source(name));
    ASSERT_TRUE(t.ok()) << t.error().message;
    Design d = Design::FromTemplate(*t);
    const Eigen::Vector3d pivot = PlacementPivot(*t, d);
    for (double yaw : {0.0, 90.0, 180.0, 270.0, 33.0}) {
      Placement p;
      p.yaw_deg = yaw;
      auto solver = MechanismSolver::Create(*t, PlaceDesign(*t, d, pivot, p), nullptr, SolverOptions{});
      ASSERT_TRUE(solver.ok()) << solver.error().message;
      std::vector<Violation> violated;
      EXPECT_LE((*solver)->MaxHardResidual(&violated), 1e-6) << "yaw " << yaw << ": " << Describe(violated, 3);
    }
  }
}

// The fit shrinks TAPPING as one into a box too small for it at its own size (80 %).
TEST(SessionFit, ShrinksAProportionalMechanismIntoABoxTooSmallForIt) {
  auto t = LoadTemplate(Source("templates/tapping.json"));
  ASSERT_TRUE(t.ok()) << t.error().message;
  Design d = Design::FromTemplate(*t);
  Box3 need;
  for (size_t i = 0; i < t->components.size(); ++i) need.Extend(d.position(static_cast<int>(i)));
  // 80 % of the mechanism's box (its parts' centres' box, 68 x 85 x 16 mm, and 8 mm each side for
  // the disks and the elliptic gears about them), with the shell's clearance (1.6 mm) about it.
  const Eigen::Vector3d half = 0.4 * (need.size() + Eigen::Vector3d(16, 16, 17)) + Eigen::Vector3d::Constant(1.6);
  std::string path = testing::ScratchPath("small_palm.obj");
  ASSERT_TRUE(WriteObj(testing::MakeBox(need.center() - half, need.center() + half), path).ok());
  SessionOptions o = testing::WithSharedGridCache();
  o.shape.yaw_deg = 0;
  auto s = Session::Open(Source("templates/tapping.json"), path, o);
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_FALSE((*s)->VerifyContainment().is_ok);  // at its own size it does not fit
  FitOptions fo;
  fo.seconds = std::numeric_limits<double>::infinity();
  FitReport r = (*s)->Fit(fo);
  for (const auto& a : r.attempts)
    std::printf("  %s: %s%s, margin %.3f at %s %s\n", a.placement.Describe().c_str(), a.valid ? "valid" : "not valid",
                a.contained ? ", contained" : "", a.margin_mm, a.worst.c_str(), a.note.c_str());
  ASSERT_GE(r.chosen, 0) << r.message;
  EXPECT_TRUE(r.contained) << r.message;
  EXPECT_LE(WorstHard(**s), (*s)->solver().options().hard_tolerance_mm);
  EXPECT_TRUE((*s)->VerifyContainment().is_ok);
  // The mechanism is smaller (by the placement's scale, or the local solve's, which may move the
  // group's size too), and every member of the group moved by one factor.
  const auto& f = (*s)->mechanism().functionals.at(0);
  ASSERT_EQ(f.type, FunctionalType::kProportional);
  const double factor = (*s)->design().parts[f.parts[0]].s[f.slots[0]] / f.values[0];
  EXPECT_LT(factor, 0.95) << r.message;
  for (size_t k = 0; k < f.parts.size(); ++k)
    EXPECT_NEAR((*s)->design().parts[f.parts[k]].s[f.slots[k]] / f.values[k], factor, 1e-5);
}

}  // namespace
}  // namespace cogform
