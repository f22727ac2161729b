#include "io/file_cache.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/scratch.h"
#include "support/shapes.h"

namespace cogform {
namespace {

namespace fs = std::filesystem;

// A store that counts what it is asked, around the file store.
class CountingStore : public SdfGridStore {
 public:
  explicit CountingStore(std::string dir) : files_(std::move(dir)) {}
  std::optional<SdfGrid> Find(const std::string& key) const override {
    auto g = files_.Find(key);
    ++(g ? found : missed);
    return g;
  }
  void Keep(const std::string& key, const SdfGrid& grid) const override {
    ++kept;
    files_.Keep(key, grid);
  }
  mutable int found = 0, missed = 0, kept = 0;

 private:
  FileSdfStore files_;
};

void ExpectSameField(const SdfGrid& a, const SdfGrid& b) {
  ASSERT_EQ(a.voxel_size(), b.voxel_size());
  ASSERT_EQ(a.origin(), b.origin());
  for (int k = 0; k < 3; ++k) ASSERT_EQ(a.dims()[k], b.dims()[k]);
  for (double x = -22; x <= 22; x += 1.7)
    for (double y = -22; y <= 22; y += 2.3)
      for (double z = -22; z <= 22; z += 3.1) {
        double p[3] = {x, y, z};
        ASSERT_EQ(a.Distance(p), b.Distance(p)) << "at " << x << ", " << y << ", " << z;
      }
}

TEST(SdfGridBytes, RoundTripGivesTheSameFieldAndAnythingElseIsRefused) {
  auto grid = SdfGrid::Build(testing::MakeSphere(20, 4), {1.0, 256, 4});
  ASSERT_TRUE(grid.ok()) << grid.error().message;
  std::string bytes = grid->ToBytes();
  auto back = SdfGrid::FromBytes(bytes);
  ASSERT_TRUE(back.ok()) << back.error().message;
  ExpectSameField(*grid, *back);

  EXPECT_FALSE(SdfGrid::FromBytes(bytes.substr(0, bytes.size() - 1)).ok()) << "one byte short";
  EXPECT_FALSE(SdfGrid::FromBytes(bytes + "x").ok()) << "one byte long";
  EXPECT_FALSE(SdfGrid::FromBytes("").ok());
  std::string other = bytes;
  other[0] = 'X';
  EXPECT_FALSE(SdfGrid::FromBytes(other).ok()) << "another format";
  std::string bad_dims = bytes;
  bad_dims[8 + 4 * sizeof(double)] = static_cast<char>(0xff);  // the first dimension's low byte
  EXPECT_FALSE(SdfGrid::FromBytes(bad_dims).ok()) << "dimensions that do not match the size";
}

TEST(FileSdfStore, ASecondBuildReadsTheFieldTheFirstKept) {
  fs::path dir = testing::ScratchPath("sdf-store");
  auto store = std::make_shared<CountingStore>(dir.string());
  SdfGridOptions options{1.0, 256, 4, store};
  Mesh sphere = testing::MakeSphere(20, 4);
  auto first = SdfGrid::Build(sphere, options);
  ASSERT_TRUE(first.ok()) << first.error().message;
  EXPECT_EQ(store->missed, 1);
  EXPECT_EQ(store->kept, 1);
  EXPECT_TRUE(fs::exists(dir / (SdfGrid::StoreKey(sphere, options) + ".bin")));
  auto second = SdfGrid::Build(sphere, options);
  ASSERT_TRUE(second.ok());
  EXPECT_EQ(store->found, 1);
  EXPECT_EQ(store->kept, 1) << "a field found is not written again";
  ExpectSameField(*first, *second);

  // Another mesh or another voxel is another entry.
  Mesh moved = sphere;
  moved.vertices[0].x() += 1e-9;
  EXPECT_NE(SdfGrid::StoreKey(moved, options), SdfGrid::StoreKey(sphere, options));
  SdfGridOptions finer = options;
  finer.voxel_size_mm = 0.5;
  EXPECT_NE(SdfGrid::StoreKey(sphere, finer), SdfGrid::StoreKey(sphere, options));
}

TEST(FileSdfStore, AFileThatIsNotAFieldIsBuiltAgain) {
  fs::path dir = testing::ScratchPath("sdf-store-broken");
  fs::create_directories(dir);
  auto store = std::make_shared<CountingStore>(dir.string());
  SdfGridOptions options{1.0, 256, 4, store};
  Mesh box = testing::MakeBox({-10, -10, -10}, {10, 10, 10});
  std::ofstream(dir / (SdfGrid::StoreKey(box, options) + ".bin")) << "half a field";
  auto grid = SdfGrid::Build(box, options);
  ASSERT_TRUE(grid.ok()) << grid.error().message;
  EXPECT_EQ(store->missed, 1);
  EXPECT_EQ(store->kept, 1) << "the broken file is replaced";
  double centre[3] = {0, 0, 0};
  EXPECT_NEAR(grid->Distance(centre), -10, 0.1);
  EXPECT_EQ(store->Find(SdfGrid::StoreKey(box, options)).has_value(), true);
}

TEST(TrimCache, DropsTheFilesUsedLongestAgoUntilTheRestFit) {
  fs::path dir = testing::ScratchPath("trim");
  fs::create_directories(dir);
  auto now = fs::file_time_type::clock::now();
  for (int i = 0; i < 4; ++i) {
    fs::path p = dir / ("entry-" + std::to_string(i));
    std::ofstream(p) << std::string(1000, 'x');
    fs::last_write_time(p, now - std::chrono::hours(10 - i));  // entry-0 is the oldest
  }
  TrimCache(dir.string(), 4000);
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(fs::exists(dir / ("entry-" + std::to_string(i)))) << "all fit";
  TrimCache(dir.string(), 2500);
  EXPECT_FALSE(fs::exists(dir / "entry-0"));
  EXPECT_FALSE(fs::exists(dir / "entry-1"));
  EXPECT_TRUE(fs::exists(dir / "entry-2"));
  EXPECT_TRUE(fs::exists(dir / "entry-3"));
  TrimCache((dir / "absent").string(), 0);  // a folder that is not there is left alone
}

}  // namespace
}  // namespace cogform
