#include "fabrication/fab_options.h"

#include <gtest/gtest.h>

namespace cogform {
namespace {

TEST(FabOptions, TheDefaultVoxelIsAQuarterMillimetrePer200AndAtMostAThirdOfTheShell) {
  FabOptions o;
  EXPECT_NEAR(o.VoxelFor(200, 1.2), 0.25, 1e-12);
  EXPECT_NEAR(o.VoxelFor(400, 1.2), 0.4, 1e-12);  // d_O / 3
  EXPECT_NEAR(o.VoxelFor(400, 0.6), 0.2, 1e-12);
  o.voxel_mm = 0.3;
  EXPECT_EQ(o.VoxelFor(200, 1.2), 0.3);
}

TEST(FabOptions, AVoxelTooCoarseForTheShellIsRefusedAndABorderlineOneWarned) {
  FabOptions o;
  std::vector<std::string> warnings;
  auto coarse = o.Validate(0.7, 1.2, 0.4, &warnings);
  ASSERT_FALSE(coarse.ok());
  EXPECT_NE(coarse.error().message.find("too coarse for the shell"), std::string::npos) << coarse.error().message;
  EXPECT_TRUE(o.Validate(0.5, 1.2, 0.4, &warnings).ok());
  ASSERT_FALSE(warnings.empty());
  EXPECT_NE(warnings[0].find("under 3 voxels"), std::string::npos);
  warnings.clear();
  EXPECT_TRUE(o.Validate(0.25, 1.2, 0.4, &warnings).ok());
  EXPECT_TRUE(warnings.empty());
  // A solid body has no shell to be too thin.
  o.solid = true;
  EXPECT_TRUE(o.Validate(2.0, 1.2, 0.4, &warnings).ok());
}

TEST(FabOptions, OutOfRangeValuesAreRefused) {
  FabOptions o;
  o.chord_tolerance_mm = 0;
  EXPECT_FALSE(o.Validate(0.25, 1.2, 0.4, nullptr).ok());
  o = FabOptions();
  o.check_density = 0;
  EXPECT_FALSE(o.Validate(0.25, 1.2, 0.4, nullptr).ok());
  EXPECT_FALSE(FabOptions().Validate(0.25, 0, 0.4, nullptr).ok());  // no shell, not solid
}

TEST(FabOptions, SplitPlanesParse) {
  auto flat = ParseSplitPlane("1,2,3");
  ASSERT_TRUE(flat.ok());
  ASSERT_TRUE(flat->has_value());
  EXPECT_EQ((*flat)->point, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ((*flat)->normal, Eigen::Vector3d::UnitZ());
  auto tilted = ParseSplitPlane("0,0,10:0,2,0");
  ASSERT_TRUE(tilted.ok());
  EXPECT_NEAR(((*tilted)->normal - Eigen::Vector3d::UnitY()).norm(), 0, 1e-12);
  EXPECT_FALSE(ParseSplitPlane("off")->has_value());
  for (const char* bad : {"1,2", "a,b,c", "0,0,0:0,0,0", "1,2,3:", "1,2,3x"}) {
    auto r = ParseSplitPlane(bad);
    EXPECT_FALSE(r.ok()) << bad;
    if (!r.ok()) {
      EXPECT_NE(r.error().message.find("--split-plane"), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace cogform
