#include "constraints/handle_at_end.h"

#include <memory>

#include "support/gradient_check.h"

namespace cogform {
namespace {
using testing::GradientsAgree;
using testing::MaxAbs;
using testing::Residuals;

TEST(HandleAtEnd, ZeroAtTheEnd) {
  double xb[3] = {70, 8, 30}, db[3] = {1, 0, 0}, sb[4] = {40, 3, 0, 0}, xh[3] = {90, 8, 30};
  std::unique_ptr<ceres::CostFunction> f(HandleAtEnd::Create(1));
  EXPECT_LT(MaxAbs(Residuals(f.get(), {xb, db, sb, xh})), 1e-14);
  double other[3] = {50, 8, 30};
  std::unique_ptr<ceres::CostFunction> g(HandleAtEnd::Create(-1));
  EXPECT_LT(MaxAbs(Residuals(g.get(), {xb, db, sb, other})), 1e-14);
}

TEST(HandleAtEnd, KnownViolation) {
  double xb[3] = {70, 8, 30}, db[3] = {0, 0, 1}, sb[4] = {40, 3, 0, 0}, xh[3] = {71, 8, 48};
  std::unique_ptr<ceres::CostFunction> f(HandleAtEnd::Create(1));
  auto r = Residuals(f.get(), {xb, db, sb, xh});
  EXPECT_NEAR(r[0], 1, 1e-14);
  EXPECT_NEAR(r[1], 0, 1e-14);
  EXPECT_NEAR(r[2], -2, 1e-14);
}

TEST(HandleAtEnd, GradientMatchesFiniteDifferences) {
  double xb[3] = {70, 8, 30}, db[3] = {0.6, 0.1, 0.79}, sb[4] = {40, 3, 0, 0}, xh[3] = {80, 9, 45};
  std::unique_ptr<ceres::CostFunction> f(HandleAtEnd::Create(-1));
  EXPECT_TRUE(GradientsAgree(f.get(), {xb, db, sb, xh}));
}

}  // namespace
}  // namespace cogform
