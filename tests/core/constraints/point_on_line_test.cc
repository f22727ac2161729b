#include "constraints/point_on_line.h"

#include <cmath>
#include <memory>

#include "model/component_kind.h"
#include "support/gradient_check.h"

namespace cogform {
namespace {
using testing::GradientsAgree;
using testing::MaxAbs;
using testing::Residuals;

TEST(PointOnLine, ZeroAnywhereAlongTheLine) {
  double xa[3] = {0, 0, 0}, da[3] = {0, 1, 0}, xb[3] = {0, 500, 0}, db[3] = {0, 1, 0}, sb[4] = {1.5, 10, 0, 0};
  std::unique_ptr<ceres::CostFunction> f(PointOnLine::Create(0, slot::kLength));
  EXPECT_LT(MaxAbs(Residuals(f.get(), {xa, da, xb, db, sb})), 1e-15);
}

TEST(PointOnLine, DistanceFromTheLineOnAKnownOffset) {
  double xa[3] = {0, 0, 0}, da[3] = {0, 1, 0}, xb[3] = {3, 7, 4}, db[3] = {0, 1, 0}, sb[4] = {1.5, 10, 0, 0};
  std::unique_ptr<ceres::CostFunction> f(PointOnLine::Create(1, slot::kLength));
  auto r = Residuals(f.get(), {xa, da, xb, db, sb});
  EXPECT_NEAR(std::hypot(r[0], r[1]), 5, 1e-12);
}

TEST(PointOnLine, GradientMatchesFiniteDifferences) {
  double xa[3] = {0.2, 0, 0.1}, da[3] = {0.1, 0.98, 0.05}, xb[3] = {3, 7, 4}, db[3] = {0.05, 0.99, -0.1},
         sb[4] = {1.5, 10, 0, 0};
  std::unique_ptr<ceres::CostFunction> f(PointOnLine::Create(-1, slot::kLength));
  EXPECT_TRUE(GradientsAgree(f.get(), {xa, da, xb, db, sb}, 1e-4));
}

}  // namespace
}  // namespace cogform
