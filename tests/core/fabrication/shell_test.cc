#include "fabrication/shell.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "fabrication/fab_check.h"
#include "support/shapes.h"
#include "support/scratch.h"

namespace cogform {
namespace {

// FABRICATION.md 5.11: a sphere of radius 20 mm with a 2 mm shell at h = 0.25 mm.
TEST(Shell, SphereShellHasTheVolumeAndTheWallOfTwoSpheres) {
  Mesh sphere = testing::MakeSphere(20, 6);
  auto shell = BuildShell(sphere, 0.25, 2.0, false, "", Progress());
  ASSERT_TRUE(shell.ok()) << shell.error().message;
  auto mesh = shell->shell.ToMesh(0.02, Progress(), "shell");
  ASSERT_TRUE(mesh.ok());
  double exact = 4.0 / 3.0 * M_PI * (20 * 20 * 20 - 18 * 18 * 18);
  EXPECT_NEAR(SignedVolume(*mesh) / exact, 1.0, 0.01);
  // The wall, by rays from the outer surface straight in.
  MeshDistance wall(*mesh);
  double lo = 1e9, hi = 0;
  for (const auto& v : sphere.vertices) {
    // A little off the vertex, so that the ray does not run through the voxel mesh's corners.
    Eigen::Vector3d in = -(v + Eigen::Vector3d(0.0123, 0.0217, 0.0071)).normalized();
    double t = wall.Ray(v + 0.5 * in, in);  // from inside the wall, to its inner face
    ASSERT_GT(t, 0);
    lo = std::min(lo, t + 0.5), hi = std::max(hi, t + 0.5);
  }
  EXPECT_NEAR(lo, 2.0, 0.1);
  EXPECT_NEAR(hi, 2.0, 0.1);
}

TEST(Shell, SolidBodyIsTheShapeItself) {
  auto shell = BuildShell(testing::MakeSphere(10, 5), 0.25, 1.2, true, "", Progress());
  ASSERT_TRUE(shell.ok());
  auto mesh = shell->shell.ToMesh(0, Progress(), "solid");
  ASSERT_TRUE(mesh.ok());
  EXPECT_NEAR(SignedVolume(*mesh) / (4.0 / 3.0 * M_PI * 1000), 1.0, 0.01);
  EXPECT_EQ(CountPieces(*mesh), 1);
}

TEST(Shell, AnOpenShapeIsRefusedWithItsHoles) {
  Mesh box = testing::MakeBox({0, 0, 0}, {20, 20, 20});
  box.triangles.pop_back();
  auto shell = BuildShell(box, 0.25, 1.2, false, "", Progress());
  ASSERT_FALSE(shell.ok());
  EXPECT_NE(shell.error().message.find("boundary edges"), std::string::npos) << shell.error().message;
}

TEST(Shell, TheDiskCacheGivesTheSameShellBack) {
  std::string dir = testing::ScratchPath("shell_cache");
  std::filesystem::remove_all(dir);
  Mesh box = testing::MakeBox({0, 0, 0}, {20, 20, 10.5});  // a shape no other test uses
  auto first = BuildShell(box, 0.5, 1.5, false, dir, Progress());
  ASSERT_TRUE(first.ok());
  EXPECT_FALSE(first->from_cache);
  std::string file = dir + "/shell-" + ShellCacheKey(box, 0.5, 1.5, false) + ".vdb";
  ASSERT_TRUE(std::filesystem::exists(file));
  auto loaded = FabGrid::ReadVdb(file);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_EQ(loaded->size(), 2u);
  EXPECT_EQ((*loaded)[1].second.active_voxels(), first->shell.active_voxels());
  // A different shell thickness is another entry.
  EXPECT_NE(ShellCacheKey(box, 0.5, 1.5, false), ShellCacheKey(box, 0.5, 1.2, false));
}

TEST(Shell, CancellingStopsTheShapeGrid) {
  Progress progress([](const std::string&, double) { return false; });
  auto shell = BuildShell(testing::MakeSphere(30, 5), 0.2, 1.2, false, "", progress);
  ASSERT_FALSE(shell.ok());
  EXPECT_TRUE(Progress::Cancelled(shell.error())) << shell.error().message;
}

}  // namespace
}  // namespace cogform
