#include "solver/mechanism_solver.h"

#include <gtest/gtest.h>

#include <random>

#include "constraints/expand_template.h"
#include "io/template_json.h"

namespace cogform {
namespace {

class DrivetrainSolver : public ::testing::Test {
 protected:
  void SetUp() override {
    auto t = LoadTemplate(std::string(COGFORM_SOURCE_DIR) + "/templates/drivetrain.json");
    ASSERT_TRUE(t.ok()) << t.error().message;
    template_ = *t;
  }
  std::unique_ptr<MechanismSolver> Make(const Design& d, ProjectionMethod m = ProjectionMethod::kFast) {
    SolverOptions o;
    o.method = m;
    auto s = MechanismSolver::Create(template_, d, nullptr, o);
    EXPECT_TRUE(s.ok()) << s.error().message;
    return std::move(*s);
  }
  double MaxHard(const MechanismSolver& s) {
    double m = 0;
    for (const auto& v : s.Evaluate())
      if (v.term->is_hard) m = std::max(m, v.max_abs_residual);
    return m;
  }
  int Index(const std::string& id) { return template_.IndexOf(id); }
  MechanismTemplate template_;
};

TEST_F(DrivetrainSolver, ProjectionRepairsAPerturbedState) {
  Design d = Design::FromTemplate(template_);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 0.3);
  for (size_t i = 1; i < d.parts.size(); ++i)
    for (int k = 0; k < 3; ++k) d.parts[i].x[k] += noise(rng);
  auto s = Make(d);
  EXPECT_GT(MaxHard(*s), 0.1);
  StepReport r = s->Project();
  EXPECT_TRUE(r.accepted()) << r.message;
  EXPECT_LE(MaxHard(*s), 1e-6);
}

TEST_F(DrivetrainSolver, DragPinsThePartAtTheTargetAndKeepsEveryHardConstraint) {
  auto s = Make(Design::FromTemplate(template_));
  ASSERT_TRUE(s->Project().accepted());
  int wheel = Index("wheel_rr");
  Eigen::Vector3d target = s->design().position(wheel) + Eigen::Vector3d(3, 1, 1);
  StepReport r = s->Drag(wheel, target);
  ASSERT_TRUE(r.accepted()) << r.message;
  EXPECT_LT((s->design().position(wheel) - target).norm(), 1e-12);
  EXPECT_LE(r.max_hard_residual, 1e-6);
  // The wheel stands on the ground with the new radius, and its twin follows on the axle.
  EXPECT_NEAR(s->design().parts[wheel].s[slot::kRadius], target.z(), 1e-6);
  EXPECT_NEAR(s->design().parts[Index("wheel_rl")].s[slot::kRadius], target.z(), 1e-5);
}

TEST_F(DrivetrainSolver, InfeasibleDragIsRejectedWithTheConstraintsThatRefused) {
  auto s = Make(Design::FromTemplate(template_));
  ASSERT_TRUE(s->Project().accepted());
  int wheel = Index("wheel_rr");
  Design before = s->design();
  // A wheel centre 5 mm above the ground needs a 5 mm radius; the template allows 12 at least.
  StepReport r = s->Drag(wheel, Eigen::Vector3d(55, 35, 5));
  EXPECT_FALSE(r.accepted());
  // No shape, so no containment gradient: a shorter containment step would start where the
  // first attempt did, and is not tried.
  EXPECT_EQ(r.halvings, 0);
  ASSERT_FALSE(r.violated.empty());
  bool names_the_radius_or_ground = false;
  for (const auto& v : r.violated) {
    names_the_radius_or_ground |= v.term.find("wheel") != std::string::npos;
    EXPECT_GT(v.off_by, 0);
    EXPECT_FALSE(v.components.empty()) << v.term;
  }
  EXPECT_TRUE(names_the_radius_or_ground) << Describe(r.violated.front());
  for (size_t i = 0; i < before.parts.size(); ++i)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(s->design().parts[i].x[k], before.parts[i].x[k]);
}

TEST_F(DrivetrainSolver, ReleaseKeepsAStickyUserConstraintThatCanBeRemoved) {
  auto s = Make(Design::FromTemplate(template_));
  ASSERT_TRUE(s->Project().accepted());
  int wheel = Index("wheel_fr");
  Eigen::Vector3d target = s->design().position(wheel) + Eigen::Vector3d(-2, 0, 0);
  ASSERT_TRUE(s->Drag(wheel, target).accepted());
  StepReport r = s->Release(wheel);
  EXPECT_TRUE(r.accepted()) << r.message;
  ASSERT_EQ(s->design().user.size(), 1u);
  EXPECT_EQ(s->design().user[0].component, wheel);
  EXPECT_LE(r.max_hard_residual, 1e-6);
  EXPECT_LT((s->design().position(wheel) - target).norm(), 1e-3);
  EXPECT_TRUE(s->RemoveUserConstraint(wheel).ok());
  EXPECT_TRUE(s->design().user.empty());
  EXPECT_FALSE(s->RemoveUserConstraint(wheel).ok());
}

TEST_F(DrivetrainSolver, TeethChangeKeepsTheLinearSpeed) {
  auto s = Make(Design::FromTemplate(template_));
  ASSERT_TRUE(s->Project().accepted());
  int gear = Index("gear_a");
  StepReport r = s->SetScalar(gear, slot::kTeeth, 24);
  ASSERT_TRUE(r.accepted()) << r.message;
  const auto& p = s->design().parts;
  double v = p[Index("wheel_rl")].s[slot::kRadius] * p[Index("pinion")].s[slot::kTeeth] / p[gear].s[slot::kTeeth] *
             p[Index("gear_b")].s[slot::kTeeth] / p[Index("gear_rear")].s[slot::kTeeth];
  EXPECT_NEAR(p[gear].s[slot::kTeeth], 24, 1e-6);
  EXPECT_NEAR(v, 5.5555555556, 1e-6);
  EXPECT_FALSE(s->SetScalar(gear, slot::kTeeth, 80).accepted());  // outside [10, 50]
  EXPECT_FALSE(s->SetScalar(gear, slot::kModule, 2).accepted());  // fixed by the template
}

// Callers decide on the outcome, never on the words: each kind of step says what it came to, and
// the refusals made before any solve are told apart from the solver's own.
TEST_F(DrivetrainSolver, EachStepSaysWhatItCameToAsAValue) {
  auto s = Make(Design::FromTemplate(template_));
  StepReport r = s->Project();
  EXPECT_EQ(r.outcome, StepOutcome::kProjected);
  int wheel = Index("wheel_rr"), gear = Index("gear_a");
  r = s->Drag(wheel, s->design().position(wheel) + Eigen::Vector3d(2, 0, 1));
  EXPECT_EQ(r.outcome, StepOutcome::kMoved) << r.message;
  EXPECT_TRUE(r.accepted());
  EXPECT_EQ(r.message, "moved");
  r = s->Release(wheel);
  EXPECT_EQ(r.outcome, StepOutcome::kSolved) << r.message;
  r = s->SetScalar(gear, slot::kTeeth, 22, true);
  EXPECT_EQ(r.outcome, StepOutcome::kFixed) << r.message;
  // The solver's refusal: the kept state is the last valid one.
  r = s->Drag(wheel, s->design().position(wheel) + Eigen::Vector3d(0, 0, 400));
  EXPECT_EQ(r.outcome, StepOutcome::kRejected);
  EXPECT_FALSE(r.accepted());
  EXPECT_FALSE(IsRefusedBeforeSolving(r.outcome));
  EXPECT_EQ(r.message, "rejected: the mechanism cannot follow this drag");
  // Refused by the request alone.
  const struct {
    StepReport report;
    StepOutcome outcome;
    const char* words;
  } refused[] = {
      {s->Drag(template_.ground(), Eigen::Vector3d::Zero()), StepOutcome::kNotDraggable, "cannot be dragged"},
      {s->Drag(wheel, Eigen::Vector3d(NAN, 0, 0)), StepOutcome::kTargetNotFinite, "not a finite point"},
      {s->SetScalar(gear, slot::kTeeth, 80), StepOutcome::kOutOfBounds, "outside its bounds [10, 50]"},
      {s->SetScalar(Index("motor_drive"), slot::kRadius, 7), StepOutcome::kParameterFixed, "fixed by the template"},
  };
  for (const auto& c : refused) {
    EXPECT_EQ(c.report.outcome, c.outcome) << c.report.message;
    EXPECT_FALSE(c.report.accepted());
    EXPECT_TRUE(IsRefusedBeforeSolving(c.report.outcome));
    EXPECT_NE(c.report.message.find(c.words), std::string::npos) << c.report.message;
  }
}

TEST_F(DrivetrainSolver, ThePapersBfgsProjectionIsABaselineThatAlsoWorks) {
  Design d = Design::FromTemplate(template_);
  for (size_t i = 1; i < d.parts.size(); ++i) d.parts[i].x[0] += 0.05 * static_cast<double>(i % 3);
  auto s = Make(d, ProjectionMethod::kPaper);
  StepReport r = s->Project();
  EXPECT_TRUE(r.accepted()) << r.message;
  EXPECT_LE(MaxHard(*s), 1e-6);
}

TEST_F(DrivetrainSolver, ASteadyDragStartsEachStepWhereTheLastOnesMotionGoesOn) {
  // A rear wheel pulled up and back in even steps: the wheels grow, the axles and the gears
  // follow. Each step from the continued start has less left to correct than from the last state.
  int iterations[2] = {0, 0};
  Design ends[2];
  for (int continued = 0; continued < 2; ++continued) {
    SolverOptions o;
    o.continue_drags = continued == 1;
    auto made = MechanismSolver::Create(template_, Design::FromTemplate(template_), nullptr, o);
    ASSERT_TRUE(made.ok()) << made.error().message;
    MechanismSolver& s = **made;
    ASSERT_TRUE(s.Project().accepted());
    int wheel = Index("wheel_rr");
    Eigen::Vector3d start = s.design().position(wheel);
    for (int k = 1; k <= 8; ++k) {
      StepReport r = s.Drag(wheel, start + k * Eigen::Vector3d(-0.4, 0, 0.3));
      ASSERT_TRUE(r.accepted()) << r.message;
      EXPECT_LE(r.max_hard_residual, 1e-6);
      if (k > 1) iterations[continued] += r.iterations;
    }
    ends[continued] = s.design();
  }
  EXPECT_LT(iterations[1], iterations[0]) << "steps 2 to 8, continued against not";
  int wheel = Index("wheel_rr");
  EXPECT_LT((ends[1].position(wheel) - ends[0].position(wheel)).norm(), 1e-12) << "both at the last target";
  EXPECT_NEAR(ends[1].parts[wheel].s[slot::kRadius], ends[0].parts[wheel].s[slot::kRadius], 1e-6)
      << "the wheel stands on the ground either way";
}

TEST_F(DrivetrainSolver, DraggingOnePartIntoAnotherKeepsThemTheGapApart) {
  auto s = Make(Design::FromTemplate(template_));
  ASSERT_TRUE(s->Project().accepted());
  int wheel = Index("wheel_rr");
  // Pull the right rear wheel along its axle towards the rear gear, 2 mm a step.
  for (double y = 33; y >= 5; y -= 2) s->Drag(wheel, Eigen::Vector3d(55, y, 20));
  double worst_collision = 0;
  int pairs = 0;
  for (const auto& v : s->Evaluate())
    if (v.term->category == ConstraintCategory::kCollision) {
      worst_collision = std::max(worst_collision, v.max_abs_residual);
      ++pairs;
    }
  // COLLISION holds for all 134 unconnected pairs; Evaluate lists those within reach, and every
  // other pair is clear.
  EXPECT_EQ(s->collision_pair_count(), 134);
  EXPECT_GT(pairs, 0);
  EXPECT_LT(pairs, 134);
  EXPECT_LE(worst_collision, 1e-6);
  for (auto [a, b] : UnconnectedPairs(template_)) EXPECT_GE(s->CollisionSlack(a, b), -1e-6);
  // The wheel got as close as the gear and the gap allow: gear face at |y| >= 2 + 0.4 from it.
  const auto& p = s->design();
  double gap = std::abs(p.position(wheel).y() - p.position(Index("gear_rear")).y()) - 5 - 2;
  EXPECT_GE(gap, 0.4 - 1e-6);
}

// A conflict's test solves only the parts its declarations name: the others hold still and are
// in no collision pair. The same wheel pull as above then goes into the rear gear, which is left out.
TEST_F(DrivetrainSolver, PartsLeftOutHoldStillAndCollideWithNothing) {
  auto full = Make(Design::FromTemplate(template_));
  ASSERT_TRUE(full->Project().accepted());
  const Design start = full->design();
  const int wheel = Index("wheel_rr"), axle = Index("axle_rear"), gear = Index("gear_rear");
  SolverOptions o;
  o.only_components = {wheel, axle};
  // Kept: the two parts' own declarations and the wheel on its axle; every other one names others.
  for (const auto& c : template_.connections)
    if (!(c.a == wheel && c.b == axle)) o.without_declarations.push_back(c.json_path);
  for (const auto& f : template_.functionals) o.without_declarations.push_back(f.json_path);
  for (size_t i = 0; i < template_.components.size(); ++i)
    if (static_cast<int>(i) != wheel && static_cast<int>(i) != axle) o.without_declarations.push_back(template_.components[i].json_path);
  auto s = MechanismSolver::Create(template_, start, nullptr, o);
  ASSERT_TRUE(s.ok()) << s.error().message;
  for (double y = 33; y >= 5; y -= 2) ASSERT_TRUE((*s)->Drag(wheel, Eigen::Vector3d(55, y, 20)).accepted()) << y;
  const Design& d = (*s)->design();
  EXPECT_NEAR(d.position(wheel).y(), 5, 1e-9);  // into the gear's place: nothing stops it
  EXPECT_GT((*s)->CollisionSlack(wheel, gear), 1e299);  // no pair with a part left out
  for (size_t i = 0; i < d.parts.size(); ++i) {
    if (static_cast<int>(i) == wheel || static_cast<int>(i) == axle) continue;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(d.parts[i].x[k], start.parts[i].x[k]) << template_.components[i].id;
    for (int k = 0; k < kScalarCount; ++k) EXPECT_EQ(d.parts[i].s[k], start.parts[i].s[k]) << template_.components[i].id;
  }
  // A part taken by its sizes only holds its place and is in no collision pair either.
  o.only_components = {wheel, axle, gear};
  o.sizes_only = {gear};
  auto sized = MechanismSolver::Create(template_, start, nullptr, o);
  ASSERT_TRUE(sized.ok()) << sized.error().message;
  for (double y = 33; y >= 5; y -= 2) ASSERT_TRUE((*sized)->Drag(wheel, Eigen::Vector3d(55, y, 20)).accepted()) << y;
  EXPECT_NEAR((*sized)->design().position(wheel).y(), 5, 1e-9);
  EXPECT_GT((*sized)->CollisionSlack(wheel, gear), 1e299);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ((*sized)->design().parts[gear].x[k], start.parts[gear].x[k]);
    EXPECT_EQ((*sized)->design().parts[gear].d[k], start.parts[gear].d[k]);
  }
  // Bad lists are refused with the option's name.
  o.only_components = {static_cast<int>(template_.components.size())};
  o.sizes_only.clear();
  auto bad = MechanismSolver::Create(template_, start, nullptr, o);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("only_components"), std::string::npos) << bad.error().message;
  o.only_components = {wheel, axle};
  o.sizes_only = {gear};
  auto not_among = MechanismSolver::Create(template_, start, nullptr, o);
  ASSERT_FALSE(not_among.ok());
  EXPECT_NE(not_among.error().message.find("sizes_only"), std::string::npos) << not_among.error().message;
}

TEST_F(DrivetrainSolver, AProjectionThatStallsFarFromTheManifoldEndsEarlyWithTheSameVerdict) {
  // gear_b dragged 400 mm up, away from the gear it meshes with: no projection can meet it.
  const int gear = Index("gear_b");
  auto refused = [&](int stall_iterations) {
    SolverOptions o;
    o.stall_iterations = stall_iterations;
    o.min_step_mm = o.initial_step_mm;  // one attempt, as a conflict's test makes it
    auto s = MechanismSolver::Create(template_, Design::FromTemplate(template_), nullptr, o);
    EXPECT_TRUE(s.ok());
    EXPECT_TRUE((*s)->Project().accepted());
    const Eigen::Vector3d target = (*s)->design().position(gear) + Eigen::Vector3d(0, 0, 400);
    return (*s)->Drag(gear, target);
  };
  const StepReport full = refused(0), stalled = refused(20);
  EXPECT_FALSE(full.accepted());
  EXPECT_FALSE(stalled.accepted());
  EXPECT_LT(stalled.iterations, full.iterations / 2) << full.iterations << " iterations without the stall rule";
  // A step that can be met is met as before: the stall rule only ends projections that plateau.
  for (int stall : {0, 20}) {
    SolverOptions o;
    o.stall_iterations = stall;
    auto s = MechanismSolver::Create(template_, Design::FromTemplate(template_), nullptr, o);
    ASSERT_TRUE(s.ok());
    ASSERT_TRUE((*s)->Project().accepted());
    const int wheel = Index("wheel_rr");
    EXPECT_TRUE((*s)->Drag(wheel, (*s)->design().position(wheel) + Eigen::Vector3d(0, -4, 0)).accepted()) << stall;
  }
}

TEST_F(DrivetrainSolver, AnExtraGapForOnePairHoldsItFartherApartInEverySolveAndCheck) {
  auto s = Make(Design::FromTemplate(template_));
  ASSERT_TRUE(s->Project().accepted());
  const int wheel = Index("wheel_rr"), gear = Index("gear_rear");
  EXPECT_FALSE(s->SetExtraCollisionGap(gear, Index("axle_rear"), 1));  // connected: no collision term
  EXPECT_FALSE(s->SetExtraCollisionGap(wheel, gear, -1));
  auto face_gap = [&]() {  // between the wheel's inner face and the gear's (half widths 5 and 2)
    return std::abs(s->design().position(wheel).y() - s->design().position(gear).y()) - 5 - 2;
  };
  const double at_rest = face_gap();
  ASSERT_GT(at_rest, 0.4);
  // 1 mm more than they have now: the check fails at once, and a projection moves them apart.
  const double extra = at_rest - 0.4 + 1;
  ASSERT_TRUE(s->SetExtraCollisionGap(wheel, gear, extra));
  EXPECT_NEAR(s->ExtraCollisionGap(wheel, gear), extra, 1e-12);
  std::vector<Violation> violated;
  EXPECT_NEAR(s->MaxHardResidual(&violated), 1, 1e-3) << Describe(violated, 2);
  ASSERT_TRUE(s->Project().accepted());
  EXPECT_GE(face_gap(), 0.4 + extra - 1e-6);
  EXPECT_LE(s->MaxHardResidual(), 1e-6);
  // Held in later solves too.
  ASSERT_TRUE(s->SolveFully().accepted());
  EXPECT_GE(face_gap(), 0.4 + extra - 1e-6);
  // Back to d_gap: nothing is violated, and the pair may come nearer again.
  ASSERT_TRUE(s->SetExtraCollisionGap(wheel, gear, 0));
  EXPECT_EQ(s->ExtraCollisionGap(wheel, gear), 0);
  EXPECT_LE(s->MaxHardResidual(), 1e-6);
}

// A deadline already past: the full solve's penalty stage stops early and no descent step starts;
// what it keeps is valid. Without one the same solve does more and gets nearer its target.
TEST_F(DrivetrainSolver, ASolveDeadlineEndsTheFullSolveEarlyWithAValidState) {
  Design d = Design::FromTemplate(template_);
  const int wheel = Index("wheel_fl");
  UserConstraint u;
  u.component = wheel;
  u.target = d.position(wheel) + Eigen::Vector3d(6, 0, 0);
  d.user.push_back(u);
  auto unhurried = Make(d);
  StepReport a = unhurried->SolveFully();
  auto hurried = Make(d);
  hurried->SetSolveDeadline(0);
  StepReport b = hurried->SolveFully();
  EXPECT_TRUE(b.accepted());
  EXPECT_LE(MaxHard(*hurried), hurried->options().hard_tolerance_mm);
  EXPECT_EQ(b.halvings, 0);
  EXPECT_LT(b.iterations, a.iterations);
  EXPECT_LT(unhurried->Energy(), hurried->Energy());
}

// The Newton limit is measured at the valid state and changes nothing: the next drag step is
// the one a solver that never measured it makes, bit for bit.
TEST_F(DrivetrainSolver, MeasuringTheNewtonLimitLeavesTheSolverAsItWas) {
  Design d = Design::FromTemplate(template_);
  auto measured = Make(d), untouched = Make(d);
  const double limit = measured->NewtonLimitMilliseconds();
  EXPECT_TRUE(std::isfinite(limit));
  EXPECT_GT(limit, 0);
  const int wheel = Index("wheel_rr");
  const Eigen::Vector3d target = d.position(wheel) + Eigen::Vector3d(0.5, 0, 0.3);
  StepReport a = measured->Drag(wheel, target), b = untouched->Drag(wheel, target);
  EXPECT_EQ(a.accepted(), b.accepted());
  EXPECT_EQ(a.iterations, b.iterations);
  for (size_t i = 0; i < d.parts.size(); ++i)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(measured->design().parts[i].x[k], untouched->design().parts[i].x[k]);
}

TEST(SolverOptions, ValidateThemselves) {
  SolverOptions o;
  EXPECT_TRUE(o.Validate().ok());
  o.min_step_mm = 0;
  EXPECT_FALSE(o.Validate().ok());
}

}  // namespace
}  // namespace cogform

namespace cogform {
namespace {

// A `proportional` group is held by the solver: whatever a drag does to the sizes, every member
// keeps one factor of its template value, and a value past a member's bound is refused.
TEST(ProportionalGroup, ADragKeepsEveryMemberAtOneFactor) {
  auto t = LoadTemplate(std::string(COGFORM_SOURCE_DIR) + "/templates/windup.json");
  ASSERT_TRUE(t.ok()) << t.error().message;
  const FunctionalSpec* group = nullptr;
  for (const auto& f : t->functionals)
    if (f.type == FunctionalType::kProportional && f.parts.size() > 10) group = &f;
  ASSERT_NE(group, nullptr);
  auto s = MechanismSolver::Create(*t, Design::FromTemplate(*t), nullptr, SolverOptions{});
  ASSERT_TRUE(s.ok()) << s.error().message;
  MechanismSolver& solver = **s;
  // The shoulder pulled 1 mm away from the crank axle: its distance from the axle (the arm's
  // ground link) is in the group, so the walker can only follow by growing.
  const int shoulder = t->IndexOf("shoulder_l"), axle = t->IndexOf("crank_axle");
  const Eigen::Vector3d from = solver.design().position(shoulder);
  Eigen::Vector3d away = from - solver.design().position(axle);
  away.y() = 0;
  const Eigen::Vector3d to = from + away.normalized();
  StepReport last;
  for (int k = 1; k <= 4; ++k) last = solver.Drag(shoulder, from + (to - from) * k / 4.0);
  ASSERT_TRUE(last.accepted()) << last.message << " " << Describe(last.violated, 3);
  const Design& d = solver.design();
  const double factor = d.parts[group->parts[0]].s[group->slots[0]] / group->values[0];
  EXPECT_GT(factor, 1.003);  // it grew (the axle also moved some of the way)
  for (size_t k = 0; k < group->parts.size(); ++k)
    EXPECT_NEAR(d.parts[group->parts[k]].s[group->slots[k]] / group->values[k], factor, 1e-6)
        << t->components[group->parts[k]].id << "'s " << KindInfo(t->components[group->parts[k]].kind).scalars[group->slots[k]];
  // Three times the crank is past every member's bound (2.5 times the template's).
  const Design before = solver.design();
  EXPECT_FALSE(solver.SetScalar(t->IndexOf("disk_l"), slot::kCrankRadius, 18).accepted());
  EXPECT_EQ(solver.design().parts[t->IndexOf("disk_l")].s[slot::kCrankRadius], before.parts[t->IndexOf("disk_l")].s[slot::kCrankRadius]);
}

}  // namespace
}  // namespace cogform
