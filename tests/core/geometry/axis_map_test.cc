#include "geometry/axis_map.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

namespace cogform {
namespace {

TEST(AxisMap, AScaleThenAStretchBendsWhereTheStretchBegins) {
  // x 2, then beyond 10 (the scaled coordinate) three times as fast.
  AxisMap m = AxisMap::Scale(2).Then(AxisMap::StretchBeyond(10, 3));
  EXPECT_DOUBLE_EQ(m(-4.0), -8);
  EXPECT_DOUBLE_EQ(m(5.0), 10);
  EXPECT_DOUBLE_EQ(m(6.0), 16);  // 10 + (12 - 10) * 3
  EXPECT_DOUBLE_EQ(m.min_slope(), 2);
  EXPECT_DOUBLE_EQ(m.max_slope(), 6);
  EXPECT_FALSE(m.is_identity());
  EXPECT_TRUE(AxisMap().is_identity());
  EXPECT_TRUE(AxisMap::Scale(1).Then(AxisMap::StretchBeyond(3, 1)).is_identity());
}

TEST(AxisMap, TheInverseUndoesTheMapEverywhere) {
  AxisMap m = AxisMap::Scale(0.5).Then(AxisMap::StretchBeyond(-2, 1.5)).Then(AxisMap::StretchBeyond(4, 0.25));
  AxisMap back = m.Inverse();
  for (double v = -30; v <= 30; v += 0.7) EXPECT_NEAR(back(m(v)), v, 1e-12) << v;
  EXPECT_DOUBLE_EQ(back.min_slope(), 1 / m.max_slope());
}

TEST(AxisMap, OnJetsTheDerivativeIsTheSegmentsSlope) {
  AxisMap m = AxisMap::StretchBeyond(1, 4);
  using Jet = ceres::Jet<double, 1>;
  EXPECT_DOUBLE_EQ(m(Jet(0.5, 0)).v[0], 1);
  EXPECT_DOUBLE_EQ(m(Jet(2.0, 0)).v[0], 4);
  EXPECT_DOUBLE_EQ(m(Jet(2.0, 0)).a, 5);
}

}  // namespace
}  // namespace cogform
