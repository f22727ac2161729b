#include "constraints/user_placement.h"

#include <memory>

#include "constraints/proximal_anchor.h"
#include "support/gradient_check.h"

namespace cogform {
namespace {
using testing::GradientsAgree;
using testing::Residuals;

TEST(UserPlacement, WeightedOffsetFromTheTarget) {
  double target[3] = {10, 0, 5}, at[3] = {10, 0, 5}, off[3] = {13, 0, 1};
  std::unique_ptr<ceres::CostFunction> f(UserPlacement::Create(target, 2.0));
  EXPECT_EQ(testing::MaxAbs(Residuals(f.get(), {at})), 0);
  auto r = Residuals(f.get(), {off});
  EXPECT_NEAR(r[0], 6, 1e-15);
  EXPECT_NEAR(r[2], -8, 1e-15);
  EXPECT_TRUE(GradientsAgree(f.get(), {off}));
}

TEST(ProximalAnchor, PullsTowardsTheStart) {
  double start[3] = {1, 2, 3}, p[3] = {2, 2, 1};
  ProximalAnchor<3> f(start, 1e-3);
  auto r = Residuals(&f, {p});
  EXPECT_NEAR(r[0], 1e-3, 1e-18);
  EXPECT_NEAR(r[2], -2e-3, 1e-18);
  EXPECT_TRUE(GradientsAgree(&f, {p}));
}

}  // namespace
}  // namespace cogform
