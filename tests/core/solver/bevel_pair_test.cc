// A right-angle bevel drive through the whole stack: loaded from JSON, valid as written, kept
// meshing by the solver while a shaft is dragged, and turned by the forward simulation in the
// ratio of its teeth.
#include <gtest/gtest.h>

#include "io/template_json.h"
#include "kinematics/forward_simulation.h"
#include "solver/mechanism_solver.h"

namespace cogform {
namespace {

class BevelPair : public ::testing::Test {
 protected:
  void SetUp() override {
    auto loaded = LoadTemplate(std::string(COGFORM_SOURCE_DIR) + "/tests/data/bevel_pair.json");
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    t = *loaded;
  }
  static double MaxHard(const MechanismSolver& s) { return s.MaxHardResidual(); }
  MechanismTemplate t;
};

TEST_F(BevelPair, TheTemplateMeshesAsWrittenAndStaysMeshedWhileAShaftIsDragged) {
  auto solver = MechanismSolver::Create(t, Design::FromTemplate(t), nullptr, SolverOptions{});
  ASSERT_TRUE(solver.ok()) << solver.error().message;
  MechanismSolver& s = **solver;
  bool has_bevel_term = false;
  for (const auto& term : s.hard_terms()) has_bevel_term |= term.functor == "bevel_gear_mesh";
  EXPECT_TRUE(has_bevel_term);
  EXPECT_LE(MaxHard(s), 1e-9);
  int out = t.IndexOf("axle_out"), in = t.IndexOf("bevel_in");
  Eigen::Vector3d start = s.design().position(out), in_start = s.design().position(in);
  for (int k = 1; k <= 6; ++k) {
    StepReport r = s.Drag(out, start + Eigen::Vector3d(0.5 * k, 0, 0));
    ASSERT_TRUE(r.accepted()) << r.message;
  }
  StepReport r = s.Release(out);
  EXPECT_TRUE(r.accepted()) << r.message;
  EXPECT_LE(MaxHard(s), 1e-6);
  Eigen::Vector3d target = start + Eigen::Vector3d(3, 0, 0);
  EXPECT_LT((s.design().position(out) - target).norm(), 0.05) << s.design().position(out).transpose();
  EXPECT_GT((s.design().position(in) - in_start).norm(), 0.1) << "the driving gear follows to keep the mesh";
  // The apexes still meet, with the shafts at right angles.
  const Design& d = s.design();
  int a = in, b = t.IndexOf("bevel_out");
  Eigen::Vector3d apex_a = d.position(a) + d.parts[b].s[slot::kRadius] * d.axis(a);
  Eigen::Vector3d apex_b = d.position(b) + d.parts[a].s[slot::kRadius] * d.axis(b);
  EXPECT_LT((apex_a - apex_b).norm(), 1e-6);
  EXPECT_NEAR(d.axis(a).dot(d.axis(b)), 0, 1e-6);
}

TEST_F(BevelPair, ForwardSimulationTurnsTheOutputInTheRatioOfTheTeeth) {
  auto r = SimulateMechanism(t, Design::FromTemplate(t), nullptr, {});
  ASSERT_TRUE(r.ok()) << r.error().message;
  const DriverRun& run = r->runs.front();
  EXPECT_DOUBLE_EQ(run.spin_rates[t.IndexOf("bevel_in")], 1);
  EXPECT_DOUBLE_EQ(run.spin_rates[t.IndexOf("bevel_out")], -12.0 / 24);
  EXPECT_DOUBLE_EQ(run.spin_rates[t.IndexOf("axle_out")], -0.5);
  EXPECT_TRUE(r->is_collision_free()) << r->worst_clearance_mm;
}

}  // namespace
}  // namespace cogform
