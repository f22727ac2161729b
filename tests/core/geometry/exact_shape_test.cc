#include "geometry/exact_shape.h"

#include <gtest/gtest.h>

#include <random>

#include "io/mesh_io.h"
#include "support/shapes.h"

namespace cogform {
namespace {

TEST(ExactShape, ClosestPointAndSignOnABox) {
  auto shape = ExactShape::Build(testing::MakeBox({0, 0, 0}, {10, 20, 30}));
  ASSERT_TRUE(shape.ok());
  double d;
  Eigen::Vector3d c = (*shape)->ClosestPoint({5, 5, 40}, &d);
  EXPECT_NEAR(d, 10, 1e-5);
  EXPECT_NEAR(c.z(), 30, 1e-5);
  EXPECT_NEAR((*shape)->SignedDistance({5, 5, 5}), -5, 1e-5);
  EXPECT_NEAR((*shape)->SignedDistance({-3, 5, 5}), 3, 1e-5);
}

TEST(ExactShape, InsideVotesSurviveRaysThroughEdgesAndVertices) {
  // Points on the box's diagonals send some rays straight through edges and corners.
  auto shape = ExactShape::Build(testing::MakeBox({-1, -1, -1}, {1, 1, 1}));
  ASSERT_TRUE(shape.ok());
  EXPECT_TRUE((*shape)->IsInside({0, 0, 0}));
  EXPECT_TRUE((*shape)->IsInside({0.5, 0.5, 0.5}));
  EXPECT_FALSE((*shape)->IsInside({1.5, 1.5, 1.5}));
  EXPECT_FALSE((*shape)->IsInside({2, 0, 0}));
}

// Crossings of the ray p + t dir (t > 1e-3) with every triangle, by Moller and Trumbore's test:
// what IsInside counts in Embree's one traversal, counted here without it.
int BruteForceCrossings(const Mesh& m, const Eigen::Vector3d& p, const Eigen::Vector3d& dir) {
  int n = 0;
  for (const auto& tri : m.triangles) {
    const Eigen::Vector3d a = m.vertices[tri[0]], e1 = m.vertices[tri[1]] - a, e2 = m.vertices[tri[2]] - a;
    const Eigen::Vector3d h = dir.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-12) continue;
    const Eigen::Vector3d s = p - a;
    const double u = s.dot(h) / det;
    if (u < 0 || u > 1) continue;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = dir.dot(q) / det;
    if (v < 0 || u + v > 1) continue;
    if (e2.dot(q) / det > 1e-3) ++n;
  }
  return n;
}

// The project's car (a real mesh: long thin triangles, a concave underside) and its queries.
class ExactShapeOnTheCar : public ::testing::Test {
 protected:
  void SetUp() override {
    auto read = ReadMesh(std::string(COGFORM_SOURCE_DIR) + "/assets/car.obj");
    ASSERT_TRUE(read.ok()) << read.error().message;
    mesh = *read;
    auto built = ExactShape::Build(mesh);
    ASSERT_TRUE(built.ok());
    shape = std::move(*built);
    box = BoundingBox(mesh);
  }
  Mesh mesh;
  std::unique_ptr<ExactShape> shape;
  Box3 box;
};

TEST_F(ExactShapeOnTheCar, InsideAgreesWithEveryTriangleCounted) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  const Eigen::Vector3d dir = Eigen::Vector3d(0.5773, 0.5774, 0.5775).normalized();  // IsInside's first ray
  int inside = 0, compared = 0;
  for (int k = 0; k < 300; ++k) {
    Eigen::Vector3d p = box.min + (box.size().array() * Eigen::Array3d(u(rng), u(rng), u(rng))).matrix();
    double d;
    shape->ClosestPoint(p, &d);
    if (d < 0.05) continue;  // the single-precision rays may round a grazing point either way
    bool by_count = BruteForceCrossings(mesh, p, dir) % 2 == 1;
    EXPECT_EQ(shape->IsInside(p), by_count) << "at (" << p.transpose() << "), " << d << " mm from the surface";
    inside += by_count;
    ++compared;
  }
  EXPECT_GT(compared, 250);
  EXPECT_GT(inside, 30);  // the box samples both sides
  EXPECT_LT(inside, compared - 30);
}

TEST_F(ExactShapeOnTheCar, ABoundedSearchIsExactWhateverTheBound) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.1, 1.1);
  for (int k = 0; k < 200; ++k) {
    Eigen::Vector3d p = box.min + (box.size().array() * Eigen::Array3d(u(rng), u(rng), u(rng))).matrix();
    double exact;
    Eigen::Vector3d c = shape->ClosestPoint(p, &exact);
    // A bound far too small (nothing is that near: searched again), one just above the distance,
    // and a loose one: the same point every time.
    for (double within : {0.25 * exact, exact * 1.001 + 1e-3, 3 * exact + 5}) {
      double d;
      Eigen::Vector3d b = shape->ClosestPoint(p, &d, nullptr, within);
      EXPECT_NEAR(d, exact, 1e-9) << "within " << within;
      EXPECT_LT((b - c).norm(), 1e-9);
      EXPECT_NEAR(shape->SignedDistance(p, within), shape->SignedDistance(p), 1e-9);
    }
  }
}

TEST(ExactShape, ClosestPointOnTriangleRegions) {
  Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_TRUE(ClosestPointOnTriangle({-1, -1, 0}, a, b, c).isApprox(a));
  EXPECT_TRUE(ClosestPointOnTriangle({0.2, 0.2, 3}, a, b, c).isApprox(Eigen::Vector3d(0.2, 0.2, 0)));
  EXPECT_TRUE(ClosestPointOnTriangle({1, 1, 0}, a, b, c).isApprox(Eigen::Vector3d(0.5, 0.5, 0)));
}

TEST(ExactShape, EmptyMeshIsAnError) {
  EXPECT_FALSE(ExactShape::Build(Mesh{}).ok());
}

}  // namespace
}  // namespace cogform
