#include "constraints/collision_pair.h"

#include <algorithm>
#include <memory>
#include <vector>

#include "support/gradient_check.h"

namespace cogform {
namespace {
using testing::GradientsAgree;
using testing::MaxAbs;
using testing::Residuals;

// Two 4 mm thick gears (addendum radius 11) on parallel axes along Y.
CollisionPair Gears(double gap) {
  auto samples = ShareSamples(MakeSamples(ComponentKind::kSpurGear, 4, 11));
  return CollisionPair{ComponentKind::kSpurGear, ComponentKind::kSpurGear, samples, samples, gap, {}};
}

TEST(CollisionPair, ZeroWhenApartByMoreThanTheGap) {
  std::unique_ptr<ceres::CostFunction> f(CollisionPair::Create(Gears(0.4)));
  double xa[3] = {0, 0, 0}, d[3] = {0, 1, 0}, s[4] = {10, 4, 20, 1};
  double xb[3] = {0, 4.5, 0};  // faces 0.5 mm apart, coaxial
  EXPECT_EQ(MaxAbs(Residuals(f.get(), {xa, d, s, xb, d, s})), 0);
}

TEST(CollisionPair, PenetrationDepthOnAKnownOverlap) {
  std::unique_ptr<ceres::CostFunction> f(CollisionPair::Create(Gears(0.4)));
  double xa[3] = {0, 0, 0}, d[3] = {0, 1, 0}, s[4] = {10, 4, 20, 1};
  double xb[3] = {0, 3, 0};  // 1 mm overlap of the faces: the face samples are 1 mm deep
  // deepest sample: 1 mm inside the other gear plus the 0.4 mm gap
  EXPECT_NEAR(MaxAbs(Residuals(f.get(), {xa, d, s, xb, d, s})), 1.4, 1e-9);
}

TEST(CollisionPair, GradientMatchesFiniteDifferencesWhileOverlapping) {
  std::unique_ptr<ceres::CostFunction> f(CollisionPair::Create(Gears(0.4)));
  // Separate scalar blocks: one array passed twice would be perturbed for both gears at once.
  double xa[3] = {0.1, 0, 0.2}, da[3] = {0.02, 0.999, 0.03}, sa[4] = {10, 4, 20, 1};
  double xb[3] = {15, 1.3, 8}, db[3] = {-0.01, 0.999, 0.02}, sb[4] = {10, 4, 20, 1};
  auto r = Residuals(f.get(), {xa, da, sa, xb, db, sb});
  ASSERT_GT(MaxAbs(r), 0.1) << "the configuration must overlap for the check to mean something";
  EXPECT_TRUE(GradientsAgree(f.get(), {xa, da, sa, xb, db, sb}, 1e-5));
}

// The batch that the solver's broad phase and checks use gives each sample's Slack bit for bit:
// a gear's point samples against a bar (capsule), the bar's ball chain against the gear
// (cylinder), and an axle's chain against the ground (half-space).
TEST(CollisionPair, SlacksAtOnceAreEachSlackExactly) {
  auto gear = MakeSamples(ComponentKind::kSpurGear, 4, 11), bar = MakeSamples(ComponentKind::kBar, 30, 1.25);
  CollisionPair pair{ComponentKind::kSpurGear, ComponentKind::kBar, ShareSamples(gear), ShareSamples(bar), 0.4, {}};
  double xa[3] = {0.1, 0, 0.2}, da[3] = {0.0199960012, 0.9993001050, 0.0299940018}, sa[4] = {10, 4, 20, 1};
  double xb[3] = {3, 2.5, 9}, db[3] = {0.6, 0, 0.8}, sb[4] = {30, 2.5, 0, 0};
  const double* blocks[6] = {xa, da, sa, xb, db, sb};
  std::vector<double> all(pair.num_residuals());
  pair.Slacks(blocks, all.data());
  for (int i = 0; i < pair.num_residuals(); ++i) EXPECT_EQ(all[i], pair.Slack(i, blocks)) << i;
  EXPECT_LT(*std::min_element(all.begin(), all.end()), 0);  // they overlap: some slack is negative
  CollisionPair ground{ComponentKind::kAxle, ComponentKind::kGroundPlane, ShareSamples(MakeSamples(ComponentKind::kAxle, 80, 1.5)), ShareSamples({}), 0.4, {}};
  double xg[3] = {0, 0, 0}, dg[3] = {0, 0, 1}, sg[4] = {0, 0, 0, 0}, xx[3] = {0, 0, 1.0}, dx[3] = {0, 0.6, 0.8},
         sx[4] = {1.5, 80, 0, 0};
  const double* gb[6] = {xx, dx, sx, xg, dg, sg};
  std::vector<double> g(ground.num_residuals());
  ground.Slacks(gb, g.data());
  for (int i = 0; i < ground.num_residuals(); ++i) EXPECT_EQ(g[i], ground.Slack(i, gb)) << i;
}

TEST(CollisionPair, AxleBallChainAgainstTheGround) {
  auto chain = MakeSamples(ComponentKind::kAxle, 80, 1.5);
  CollisionPair pair{ComponentKind::kAxle, ComponentKind::kGroundPlane, ShareSamples(chain), ShareSamples({}), 0.4, {}};
  std::unique_ptr<ceres::CostFunction> f(CollisionPair::Create(pair));
  double xa[3] = {0, 0, 1.0}, da[3] = {0, 1, 0}, sa[4] = {1.5, 80, 0, 0};
  double xg[3] = {0, 0, 0}, dg[3] = {0, 0, 1}, sg[4] = {0, 0, 0, 0};
  // Every ball of radius 1.5 at height 1 dips 0.5 mm below the ground, plus the gap.
  EXPECT_NEAR(MaxAbs(Residuals(f.get(), {xa, da, sa, xg, dg, sg})), 0.9, 1e-12);
}

}  // namespace
}  // namespace cogform

namespace cogform {
namespace {
using testing::GradientsAgree;
using testing::Residuals;

// The axle ball chain above the ground, every sample held: its slack is the height of the balls'
// bottoms over the ground minus the gap, so each case sets the slack exactly.
struct HeldChain {
  CollisionPair pair;
  HeldChain() : pair{ComponentKind::kAxle, ComponentKind::kGroundPlane, ShareSamples(MakeSamples(ComponentKind::kAxle, 80, 1.5)), ShareSamples({}), 0.4, {}} {
    std::vector<int> all;
    for (int i = 0; i < pair.num_residuals(); ++i) all.push_back(i);
    pair = pair.Subset(all, std::vector<char>(all.size(), 1));
  }
  double Residual(double slack) {
    std::unique_ptr<ceres::CostFunction> f(CollisionPair::Create(pair));
    double xa[3] = {0, 0, 1.5 + 0.4 + slack}, da[3] = {0, 1, 0}, sa[4] = {1.5, 80, 0, 0};
    double xg[3] = {0, 0, 0}, dg[3] = {0, 0, 1}, sg[4] = {0, 0, 0, 0};
    return Residuals(f.get(), {xa, da, sa, xg, dg, sg})[0];
  }
};

TEST(CollisionPairHold, FollowsTheHingeInsideAndKeepsAGradientJustClear) {
  HeldChain chain;
  const double w = CollisionPair::kHoldWidth;
  EXPECT_NEAR(chain.Residual(-0.3), -0.3, 1e-12);               // deep: the plain hinge
  EXPECT_NEAR(chain.Residual(0), -w / 4, 1e-12);                // at contact: -(w)^2 / 4w
  EXPECT_NEAR(chain.Residual(0.5 * w), -w / 16, 1e-12);         // clear, inside the width
  EXPECT_EQ(chain.Residual(w + 1e-3), 0);                        // clear by more than the width
  CollisionPair plain = chain.pair;
  plain.holds.clear();
  std::unique_ptr<ceres::CostFunction> f(CollisionPair::Create(plain));
  double xa[3] = {0, 0, 1.9 + 0.5 * w}, da[3] = {0, 1, 0}, sa[4] = {1.5, 80, 0, 0};
  double xg[3] = {0, 0, 0}, dg[3] = {0, 0, 1}, sg[4] = {0, 0, 0, 0};
  EXPECT_EQ(Residuals(f.get(), {xa, da, sa, xg, dg, sg})[0], 0);  // unheld: nothing there
}

TEST(CollisionPairHold, SubsetHoldsOnlyTheFlaggedSamplesAndTheGradientAgrees) {
  CollisionPair pair{ComponentKind::kAxle, ComponentKind::kGroundPlane, ShareSamples(MakeSamples(ComponentKind::kAxle, 80, 1.5)), ShareSamples({}), 0.4, {}};
  CollisionPair sub = pair.Subset({0, 1}, {1, 0});
  ASSERT_EQ(sub.num_residuals(), 2);
  std::unique_ptr<ceres::CostFunction> f(CollisionPair::Create(sub));
  double xa[3] = {0.2, 0.1, 1.9 + 0.02}, da[3] = {0.02, 0.9998, 0}, sa[4] = {1.5, 80, 0, 0};  // level: both 0.02 clear
  double xg[3] = {0, 0, 0}, dg[3] = {0, 0, 1}, sg[4] = {0, 0, 0, 0};
  auto r = Residuals(f.get(), {xa, da, sa, xg, dg, sg});
  EXPECT_LT(r[0], 0);   // held, clear by less than the width
  EXPECT_EQ(r[1], 0);   // the same clearance, not held
  EXPECT_TRUE(GradientsAgree(f.get(), {xa, da, sa, xg, dg, sg}, 1e-5));
  EXPECT_TRUE(pair.Subset({0, 1}, {0, 0}).holds.empty());  // nothing held: the plain pair
}

}  // namespace
}  // namespace cogform
