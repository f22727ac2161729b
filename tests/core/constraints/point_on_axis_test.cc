#include "constraints/point_on_axis.h"

#include <cmath>
#include <memory>

#include "model/component_kind.h"
#include "support/gradient_check.h"

namespace cogform {
namespace {
using testing::GradientsAgree;
using testing::MaxAbs;
using testing::Residuals;

// An axle along +Y at the origin, 40 mm long; a 4 mm thick gear on it.
struct Fixture {
  double xa[3] = {0, 0, 0}, da[3] = {0, 1, 0}, sa[4] = {1.5, 40, 0, 0};
  double xb[3] = {0, 10, 0}, db[3] = {0, 1, 0}, sb[4] = {8, 4, 16, 1};
};

TEST(PointOnAxis, ZeroForACentredGearWithinTheSpan) {
  Fixture s;
  std::unique_ptr<ceres::CostFunction> f(PointOnAxis::Create(0, slot::kLength, 1));
  EXPECT_LT(MaxAbs(Residuals(f.get(), {s.xa, s.da, s.sa, s.xb, s.db, s.sb})), 1e-15);
}

TEST(PointOnAxis, KnownOffsetAndOverhang) {
  Fixture s;
  s.xb[0] = 0.5;   // 0.5 mm off the axis
  s.xb[1] = 19.0;  // centre 19 mm out: 1 mm of the 4 mm gear overhangs the 20 mm half length
  std::unique_ptr<ceres::CostFunction> f(PointOnAxis::Create(0, slot::kLength, 1));
  auto r = Residuals(f.get(), {s.xa, s.da, s.sa, s.xb, s.db, s.sb});
  EXPECT_NEAR(std::hypot(r[0], r[1]), 0.5, 1e-12);
  EXPECT_NEAR(r[2], -1.0, 1e-12);
  EXPECT_NEAR(r[3], 0.0, 1e-15);
}

TEST(PointOnAxis, EndPointOfABeam) {
  Fixture s;
  // A beam of length 30 along +Y centred at y = -10: its end+ at y = 5 lies on the axle.
  double xb[3] = {0, -10, 0}, db[3] = {0, 1, 0}, sb[4] = {30, 5, 0, 0};
  std::unique_ptr<ceres::CostFunction> f(PointOnAxis::Create(1, slot::kBeamLength, 0));
  EXPECT_LT(MaxAbs(Residuals(f.get(), {s.xa, s.da, s.sa, xb, db, sb})), 1e-15);
}

TEST(PointOnAxis, GradientMatchesFiniteDifferences) {
  Fixture s;
  s.xb[0] = 0.3, s.xb[1] = 19.5, s.xb[2] = -0.2;
  double da[3] = {0.1, 0.98, 0.05}, db[3] = {0.05, 0.99, -0.1};
  std::unique_ptr<ceres::CostFunction> f(PointOnAxis::Create(1, slot::kLength, 1));
  EXPECT_TRUE(GradientsAgree(f.get(), {s.xa, da, s.sa, s.xb, db, s.sb}, 1e-4));
}

TEST(PointOnAxis, SlackMovesTheSpanBoundInwards) {
  Fixture s;
  s.xb[1] = 18.0;  // exactly at the span's end for a 4 mm gear
  std::unique_ptr<ceres::CostFunction> exact(PointOnAxis::Create(0, slot::kLength, 1, 0));
  std::unique_ptr<ceres::CostFunction> slack(PointOnAxis::Create(0, slot::kLength, 1, 1e-3));
  EXPECT_NEAR(Residuals(exact.get(), {s.xa, s.da, s.sa, s.xb, s.db, s.sb})[2], 0, 1e-15);
  EXPECT_NEAR(Residuals(slack.get(), {s.xa, s.da, s.sa, s.xb, s.db, s.sb})[2], -1e-3, 1e-12);
}

}  // namespace
}  // namespace cogform
