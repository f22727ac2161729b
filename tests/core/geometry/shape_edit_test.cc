#include "geometry/shape_edit.h"

#include <gtest/gtest.h>

#include <random>

#include "support/shapes.h"

namespace cogform {
namespace {

using testing::MakeBox;

TEST(ShapeEdit, NonUniformScaleScalesEachAxisAboutTheOrigin) {
  Mesh box = MakeBox({-10, -5, 0}, {10, 5, 8});
  ShapeEdit e;
  e.scale = {1.5, 2, 0.5};
  auto out = ApplyShapeEdit(box, e);
  ASSERT_TRUE(out.ok()) << out.error().message;
  Box3 b = BoundingBox(*out);
  EXPECT_DOUBLE_EQ(b.min.x(), -15);
  EXPECT_DOUBLE_EQ(b.max.y(), 10);
  EXPECT_DOUBLE_EQ(b.min.z(), 0);  // the ground stays at z = 0
  EXPECT_DOUBLE_EQ(b.max.z(), 4);
  EXPECT_NEAR(SignedVolume(*out), 20 * 10 * 8 * 1.5, 1e-9);
}

TEST(ShapeEdit, SlabStretchMovesTheFarSideAndKeepsTheNearSide) {
  Mesh box = MakeBox({-10, -5, 0}, {10, 5, 8});
  ShapeEdit e;
  e.slabs.push_back({0, 2, 6});  // beyond x = 2 the 8 mm become 14 mm
  auto out = ApplyShapeEdit(box, e);
  ASSERT_TRUE(out.ok()) << out.error().message;
  Box3 b = BoundingBox(*out);
  EXPECT_DOUBLE_EQ(b.min.x(), -10);
  EXPECT_DOUBLE_EQ(b.max.x(), 16);
  EXPECT_NEAR(SignedVolume(*out), 26 * 10 * 8, 1e-9);
  // Shortening works the same way and stays unfolded.
  e.slabs[0].amount_mm = -4;
  out = ApplyShapeEdit(box, e);
  ASSERT_TRUE(out.ok());
  EXPECT_DOUBLE_EQ(BoundingBox(*out).max.x(), 6);
  EXPECT_GT(SignedVolume(*out), 0);
}

TEST(ShapeEdit, RefusesEditsThatCannotBeApplied) {
  Mesh box = MakeBox({-10, -5, 0}, {10, 5, 8});
  ShapeEdit e;
  e.scale = {0, 1, 1};
  auto out = ApplyShapeEdit(box, e);
  ASSERT_FALSE(out.ok());
  EXPECT_NE(out.error().message.find("scale along x"), std::string::npos);
  e = {};
  e.slabs.push_back({1, 9, 1});
  out = ApplyShapeEdit(box, e);
  ASSERT_FALSE(out.ok());
  EXPECT_NE(out.error().message.find("outside the shape"), std::string::npos) << out.error().message;
  e.slabs[0] = {0, 0, -9.5};
  out = ApplyShapeEdit(box, e);
  ASSERT_FALSE(out.ok());
  EXPECT_NE(out.error().message.find("fold"), std::string::npos) << out.error().message;
  // A stretch of 1e9 mm would make the distance grid follow it: refused past ten times the size.
  e.slabs[0] = {0, 0, 1e9};
  out = ApplyShapeEdit(box, e);
  ASSERT_FALSE(out.ok());
  EXPECT_NE(out.error().message.find("more than ten times its 20.0 mm along x"), std::string::npos) << out.error().message;
  e.slabs[0] = {0, 0, 150};  // 20 mm long, stretched by 150 to 170: allowed
  EXPECT_TRUE(ApplyShapeEdit(box, e).ok());
}

// The edit as the paper's steps, one after another on the vertices: the scale, then each slab
// stretch of the part beyond its cut. ApplyShapeEdit composes them into one map per axis first.
Mesh EditedStepByStep(Mesh m, const ShapeEdit& e) {
  for (auto& v : m.vertices) v = v.cwiseProduct(e.scale);
  for (const auto& s : e.slabs) {
    const double far = BoundingBox(m).max[s.axis], factor = (far - s.cut_mm + s.amount_mm) / (far - s.cut_mm);
    for (auto& v : m.vertices)
      if (v[s.axis] > s.cut_mm) v[s.axis] = s.cut_mm + (v[s.axis] - s.cut_mm) * factor;
  }
  return m;
}

TEST(ShapeEdit, TheComposedMapsAreTheStepsOneAfterAnother) {
  const Mesh sphere = testing::MakeSphere(20, 4);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0, 1);
  int applied = 0;
  for (int trial = 0; trial < 200; ++trial) {
    ShapeEdit e;
    for (int k = 0; k < 3; ++k) e.scale[k] = 0.2 + 2.5 * unit(random);
    const int slabs = trial % 4;
    for (int i = 0; i < slabs; ++i)
      e.slabs.push_back({static_cast<int>(random() % 3), -30 + 60 * unit(random), -15 + 40 * unit(random)});
    auto out = ApplyShapeEdit(sphere, e);
    if (!out.ok()) continue;  // a cut outside the shape or a fold: refused, as the steps would be
    ++applied;
    const Mesh expected = EditedStepByStep(sphere, e);
    for (size_t i = 0; i < expected.vertices.size(); ++i)
      ASSERT_LT((out->vertices[i] - expected.vertices[i]).norm(), 1e-9) << "trial " << trial << ", vertex " << i;
    EXPECT_GT(SignedVolume(*out), 0) << trial;
  }
  EXPECT_GT(applied, 60);
}

}  // namespace
}  // namespace cogform
