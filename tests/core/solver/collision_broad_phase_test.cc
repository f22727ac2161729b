// The solver makes COLLISION terms only for pairs within reach (issue 13, item 3): no pair that
// collides may be left out, and a template far larger than the old 500-part limit still solves.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <tuple>

#include "constraints/expand_template.h"
#include "io/template_json.h"
#include "solver/mechanism_solver.h"

namespace cogform {
namespace {

// The least sample slack of a pair, measured the slow way: the solver's measure, every sample.
double LeastSlack(const MechanismTemplate& t, const std::vector<SampleSet>& samples, int a, int b, const Design& d) {
  std::tie(a, b) = CollisionTermOrder(t, a, b);
  CollisionPair pair = MakeCollisionPair(t, a, b, samples);
  const double* blocks[6] = {d.parts[a].x, d.parts[a].d, d.parts[a].s, d.parts[b].x, d.parts[b].d, d.parts[b].s};
  std::vector<double> slacks(pair.num_residuals());
  pair.Slacks(blocks, slacks.data());
  double least = 1e300;
  for (double s : slacks) least = std::min(least, s);
  return least;
}

TEST(CollisionBroadPhase, NoPairThatCollidesIsOutOfReach) {
  for (const char* name : {"drivetrain", "rotors", "windup", "tapping", "gear_train"}) {
    auto t = LoadTemplate(std::string(COGFORM_SOURCE_DIR) + "/templates/" + name + ".json");
    ASSERT_TRUE(t.ok()) << t.error().message;
    const Design rest = Design::FromTemplate(*t);
    auto solver = MechanismSolver::Create(*t, rest, nullptr, SolverOptions{});
    ASSERT_TRUE(solver.ok()) << solver.error().message;
    const std::vector<SampleSet> samples = CollisionSamples(*t, rest);
    const auto all = UnconnectedPairs(*t);
    EXPECT_EQ((*solver)->collision_pair_count(), static_cast<long long>(all.size())) << name;
    std::mt19937 rng(11);
    std::normal_distribution<double> jitter(0, 12);  // mm: many pairs overlap, most do not
    int colliding = 0, within = 0;
    for (int trial = 0; trial < 30; ++trial) {
      Design d = rest;
      for (size_t i = 0; i < d.parts.size(); ++i) {
        if (t->components[i].kind == ComponentKind::kGroundPlane) continue;
        d.SetPosition(static_cast<int>(i), d.position(static_cast<int>(i)) + Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng)));
      }
      std::set<std::pair<int, int>> reached;
      (*solver)->ForEachPairWithinReach(d, 0, [&](int a, int b) {
        EXPECT_LT(a, b);
        EXPECT_TRUE(reached.insert({a, b}).second) << name << ": pair visited twice";
      });
      within += static_cast<int>(reached.size());
      for (auto [a, b] : all) {
        if (LeastSlack(*t, samples, a, b, d) >= 0) continue;
        ++colliding;
        EXPECT_TRUE(reached.count({a, b})) << name << ": " << t->components[a].id << " / " << t->components[b].id
                                           << " collides but was left out of reach";
      }
    }
    EXPECT_GT(colliding, 0) << name << ": the jitter made no collisions, so nothing was tested";
    // The point of it: far fewer pairs than all of them are within reach.
    EXPECT_LT(within, 30 * static_cast<int>(all.size())) << name;
  }
}

// A row of n free axles, 10 mm apart along x (radius 1, length 5, upright): n(n-1)/2 pairs.
MechanismTemplate RowOfAxles(int n) {
  MechanismTemplate t;
  t.name = "ROW";
  for (int i = 0; i < n; ++i) {
    ComponentSpec c;
    c.id = "a" + std::to_string(i);
    c.kind = ComponentKind::kAxle;
    c.position = Eigen::Vector3d(10.0 * i, 0, 0);
    c.axis = Eigen::Vector3d(0, 0, 1);
    c.scalars[slot::kRadius] = 1;
    c.scalars[slot::kLength] = 5;
    for (int k = 0; k < kScalarCount; ++k) c.bounds[k].lo = c.bounds[k].hi = c.scalars[k];
    t.components.push_back(c);
  }
  return t;
}

TEST(CollisionBroadPhase, AThousandsOfPartsTemplateKeepsOnlyThePairsWithinReach) {
  const int n = 3000;  // 4.5M unconnected pairs: their terms alone would take gigabytes
  const MechanismTemplate t = RowOfAxles(n);
  Design d = Design::FromTemplate(t);
  auto s = MechanismSolver::Create(t, d, nullptr, SolverOptions{});
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ((*s)->collision_pair_count(), static_cast<long long>(n) * (n - 1) / 2);
  int listed = 0;
  for (const auto& v : (*s)->Evaluate()) listed += v.term->category == ConstraintCategory::kCollision;
  EXPECT_LE(listed, 2 * n);  // neighbours only
  // Dragged into its neighbour, an axle stops d_gap from it: the pair's term is made on the way.
  const int k = n / 2;
  for (double x = 10.0 * k; x >= 10.0 * k - 9; x -= 1) (*s)->Drag(k, Eigen::Vector3d(x, 0, 0));
  const double gap = t.fabrication.min_gap;
  EXPECT_GE((*s)->design().position(k).x() - (*s)->design().position(k - 1).x(), 2.0 + gap - 1e-6);
  EXPECT_LE((*s)->MaxHardResidual(), 1e-6);
  EXPECT_GE((*s)->CollisionSlack(k, k - 1), -1e-6);
  // A state that puts two far axles on one another reads their overlap, with no term for them yet.
  Design overlapping = (*s)->design();
  overlapping.SetPosition(n - 1, overlapping.position(0) + Eigen::Vector3d(0.5, 0, 0));
  EXPECT_NEAR((*s)->MaxHardResidualAt(overlapping), 2.0 + gap - 0.5, 1e-9);
}

}  // namespace
}  // namespace cogform
