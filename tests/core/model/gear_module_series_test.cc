#include "model/gear_module_series.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace cogform {
namespace {

TEST(PreferredGearModules, AreIncreasingAndIncludeTheCommonPrintedOnes) {
  const auto& m = PreferredGearModules();
  EXPECT_TRUE(std::is_sorted(m.begin(), m.end()));
  EXPECT_EQ(std::adjacent_find(m.begin(), m.end()), m.end());
  for (double v : {0.5, 0.6, 0.8, 1.0, 1.25, 1.5, 2.0}) EXPECT_TRUE(IsPreferredGearModule(v)) << v;
  for (double v : {0.65, 0.87, 1.1, 1.75}) EXPECT_FALSE(IsPreferredGearModule(v)) << v;
}

TEST(PreferredGearModules, AroundAModuleAreTheNearestOnEitherSideWithinTheBounds) {
  EXPECT_EQ(PreferredModulesAround(0.87, 0.6, 1.5), (std::vector<double>{0.8, 0.9}));
  EXPECT_EQ(PreferredModulesAround(1.1, 0.6, 1.5), (std::vector<double>{1.0, 1.25}));
  // A preferred module is its own only choice.
  EXPECT_EQ(PreferredModulesAround(0.8, 0.6, 1.5), (std::vector<double>{0.8}));
  EXPECT_EQ(PreferredModulesAround(0.8 + 1e-12, 0.6, 1.5), (std::vector<double>{0.8}));
  // The bounds cut either side.
  EXPECT_EQ(PreferredModulesAround(0.601, 0.6, 1.5), (std::vector<double>{0.6, 0.7}));
  EXPECT_EQ(PreferredModulesAround(0.61, 0.65, 1.5), (std::vector<double>{0.7}));
  EXPECT_EQ(PreferredModulesAround(1.45, 0.6, 1.4), (std::vector<double>{1.25}));
  // No preferred module within the bounds.
  EXPECT_TRUE(PreferredModulesAround(0.85, 0.82, 0.88).empty());
}

}  // namespace
}  // namespace cogform
