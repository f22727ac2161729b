#include "fabrication/polygon2d.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "geometry/mesh_check.h"
#include "support/polygon_distance.h"

namespace cogform {
namespace {

TEST(Polygon2d, ANonConvexOutlineTriangulatesAndExtrudesClosed) {
  // A star: every other corner reflex.
  Polygon2 star;
  for (int k = 0; k < 10; ++k) {
    double r = k % 2 ? 4 : 10, a = M_PI * k / 5;
    star.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  auto tris = Triangulate(star);
  ASSERT_TRUE(tris.ok()) << tris.error().message;
  EXPECT_EQ(tris->size(), star.size() - 2);
  double area = 0;
  for (const auto& t : *tris) area += SignedArea({star[t[0]], star[t[1]], star[t[2]]});
  EXPECT_NEAR(area, SignedArea(star), 1e-9);
  auto prism = ExtrudeOutline(star, Eigen::Isometry3d::Identity(), -1, 2);
  ASSERT_TRUE(prism.ok());
  MeshCheck c = CheckMesh(*prism);
  EXPECT_TRUE(c.is_valid_solid()) << c.Describe();
  EXPECT_NEAR(c.signed_volume, 3 * SignedArea(star), 1e-9);
}

// The signed distance to a polygon the slow way: every edge, and an inside test by crossings.
TEST(Polygon2d, TheDistanceRasterIsExactInItsBandAndSignedBeyondIt) {
  // A star with long diagonal edges and a clockwise copy, at an offset that puts no vertex on the
  // lattice: every lattice point against the brute-force distance.
  Polygon2 star;
  for (int k = 0; k < 14; ++k) {
    double r = k % 2 ? 7.3 : 21.7, a = M_PI * k / 7 + 0.1;
    star.emplace_back(3.31 + r * std::cos(a), -2.17 + r * std::sin(a));
  }
  Polygon2 clockwise(star.rbegin(), star.rend());
  const double band = 4;
  for (const Polygon2* p : {&star, &clockwise}) {
    const int x0 = -25, y0 = -27, nx = 57, ny = 53;
    std::vector<float> raster = PolygonDistanceRaster(*p, x0, y0, nx, ny, band);
    ASSERT_EQ(raster.size(), size_t{nx} * ny);
    int in_band = 0, beyond = 0;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        double exact = testing::BruteForcePolygonDistance(*p, Eigen::Vector2d(x0 + i, y0 + j));
        float got = raster[size_t(j) * nx + i];
        if (std::abs(exact) < band) {
          ++in_band;
          EXPECT_NEAR(got, exact, 1e-5) << "at (" << x0 + i << ", " << y0 + j << ")";
        } else {
          ++beyond;
          EXPECT_EQ(got, exact < 0 ? -band : band) << "at (" << x0 + i << ", " << y0 + j << ")";
        }
      }
    EXPECT_GT(in_band, 500);
    EXPECT_GT(beyond, 500);
  }
}

TEST(Polygon2d, AClockwiseOutlineIsRefused) {
  Polygon2 cw = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  EXPECT_FALSE(Triangulate(cw).ok());
}

TEST(Polygon2d, ARevolvedProfileTouchingTheAxisIsClosed) {
  // A wheel's half section: hub, web, rim; two corners on the axis.
  Polygon2 profile = {{0, -5}, {4, -5}, {4, -1}, {15, -1}, {15, -5}, {18, -5}, {18, 5}, {15, 5}, {15, 1}, {4, 1}, {4, 5}, {0, 5}};
  auto wheel = RevolveProfile(profile, Eigen::Isometry3d::Identity(), 64);
  ASSERT_TRUE(wheel.ok());
  MeshCheck c = CheckMesh(*wheel);
  EXPECT_TRUE(c.is_valid_solid()) << c.Describe();
  // Pappus: the area times the path of its centroid, less the polygon's chords.
  double exact = M_PI * (4 * 4 * 10 + (15 * 15 - 4 * 4) * 2 + (18 * 18 - 15 * 15) * 10);
  EXPECT_NEAR(c.signed_volume / exact, 1, 0.01);
}

TEST(Polygon2d, TheRevolvedDistanceIsTheRoundSolidsOwn) {
  // A cylinder r 3, z in [-2, 2]: closed-form distances outside, inside, past an edge, on the axis.
  Polygon2 cylinder = {{0, -2}, {3, -2}, {3, 2}, {0, 2}};
  EXPECT_NEAR(RevolvedDistance(cylinder, 5, 0), 2, 1e-12);
  EXPECT_NEAR(RevolvedDistance(cylinder, 2.5, 1), -0.5, 1e-12);
  EXPECT_NEAR(RevolvedDistance(cylinder, 6, 6), 5, 1e-12);  // (3, 4) from the rim's corner
  // On the axis the nearest surface is a cap or the mantle, never the axis itself.
  EXPECT_NEAR(RevolvedDistance(cylinder, 0, 0), -2, 1e-12);
  EXPECT_NEAR(RevolvedDistance(cylinder, 0, 1.5), -0.5, 1e-12);
  EXPECT_NEAR(RevolvedDistance(cylinder, 0, 3), 1, 1e-12);
  // The wheel above: in the recess between hub and rim is outside, 1 mm above the web.
  Polygon2 wheel = {{0, -5}, {4, -5}, {4, -1}, {15, -1}, {15, -5}, {18, -5}, {18, 5}, {15, 5}, {15, 1}, {4, 1}, {4, 5}, {0, 5}};
  EXPECT_NEAR(RevolvedDistance(wheel, 10, 2), 1, 1e-12);
  EXPECT_NEAR(RevolvedDistance(wheel, 10, 0.5), -0.5, 1e-12);
  EXPECT_NEAR(RevolvedDistance(wheel, 16.5, 4), -1, 1e-12);
  // Every vertex of the revolved mesh lies on the round solid's surface (within the chord).
  auto mesh = RevolveProfile(wheel, Eigen::Isometry3d::Identity(), 64);
  ASSERT_TRUE(mesh.ok());
  for (const auto& v : mesh->vertices) EXPECT_NEAR(RevolvedDistance(wheel, std::hypot(v.x(), v.y()), v.z()), 0, 1e-9);
}

TEST(Polygon2d, SimplifyKeepsEveryPointWithinTheTolerance) {
  Polygon2 circle = CircleOutline(10, 1e-4);
  Polygon2 coarse = Simplify(circle, 0.01);
  EXPECT_LT(coarse.size(), circle.size());
  for (const auto& p : circle) {
    double best = 1e9;
    for (size_t i = 0; i < coarse.size(); ++i) {
      Eigen::Vector2d a = coarse[i], b = coarse[(i + 1) % coarse.size()];
      double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      best = std::min(best, (a + t * (b - a) - p).norm());
    }
    EXPECT_LE(best, 0.01 + 1e-9);
  }
}

}  // namespace
}  // namespace cogform
