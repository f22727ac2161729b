// An elliptic pair in the forward simulation: the output follows the rolling law exactly, checked
// against an independent integration of d(psi)/d(theta) = -r_a / r_b, and comes round once per
// input turn.
#include <gtest/gtest.h>

#include <cmath>

#include "io/template_json.h"
#include "kinematics/forward_simulation.h"
#include "solver/mechanism_solver.h"
#include "util/vec3.h"

namespace cogform {
namespace {

class EllipticPair : public ::testing::Test {
 protected:
  void SetUp() override {
    auto loaded = LoadTemplate(std::string(COGFORM_SOURCE_DIR) + "/tests/data/elliptic_pair.json");
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    t = *loaded;
    design = Design::FromTemplate(t);
  }
  MechanismTemplate t;
  Design design;
};

TEST_F(EllipticPair, TheTemplateMeshesAsWritten) {
  auto solver = MechanismSolver::Create(t, design, nullptr, SolverOptions{});
  ASSERT_TRUE(solver.ok()) << solver.error().message;
  bool has_term = false;
  for (const auto& v : (*solver)->Evaluate()) {
    if (v.term->is_hard) EXPECT_LE(v.max_abs_residual, 1e-9) << v.term->name;
    has_term |= v.term->functor == "elliptic_gear_mesh";
  }
  EXPECT_TRUE(has_term);
}

TEST_F(EllipticPair, TheOutputFollowsTheRollingLawAndComesRoundOncePerTurn) {
  SimulationOptions o;
  o.samples = 720;
  auto r = SimulateMechanism(t, design, nullptr, o);
  ASSERT_TRUE(r.ok()) << r.error().message;
  const DriverRun& run = r->runs.front();
  const Trajectory* out = nullptr;
  for (const auto& traj : run.trajectories)
    if (traj.component == "ellipse_b") out = &traj;
  ASSERT_NE(out, nullptr);
  EXPECT_TRUE(out->is_closed);
  // The output angle from its rim point, in b's axis frame.
  const ComponentState& b = design.parts[t.IndexOf("ellipse_b")];
  double u[3], v[3];
  PerpendicularFrame(b.d, u, v);
  auto angle_at = [&](int s) {
    Eigen::Vector3d q = out->points[s] - design.position(t.IndexOf("ellipse_b"));
    return std::atan2(q.dot(Eigen::Vector3d(v[0], v[1], v[2])), q.dot(Eigen::Vector3d(u[0], u[1], u[2])));
  };
  // Independent: integrate d(psi)/d(theta) = -r_a / (2a - r_a), r_a = p / (1 + e cos(alpha)),
  // alpha = -theta (a's periapsis starts on the line of centres), with Simpson steps.
  double a = 10, e = 0.5, p = a * (1 - e * e), psi = 0, theta = 0;
  auto rate = [&](double th) {
    double ra = p / (1 + e * std::cos(-th));
    return -ra / (2 * a - ra);
  };
  double start = angle_at(0), worst = 0;
  int steps_per_sample = 50;
  for (int s = 1; s < static_cast<int>(run.inputs.size()); ++s) {
    double h = (run.inputs[s] - run.inputs[s - 1]) / steps_per_sample;
    for (int k = 0; k < steps_per_sample; ++k, theta += h) psi += h * (rate(theta) + 4 * rate(theta + h / 2) + rate(theta + h)) / 6;
    double got = std::remainder(angle_at(s) - start - psi, 2 * M_PI);
    worst = std::max(worst, std::abs(got));
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_NEAR(psi, -2 * M_PI, 1e-9);  // one turn back for one turn in
  // Starting at a third of the input's speed: periapsis against apoapsis.
  double first = std::remainder(angle_at(1) - start, 2 * M_PI) / run.inputs[1];
  EXPECT_NEAR(first, -1.0 / 3, 1e-3);
}

}  // namespace
}  // namespace cogform
