#include "fabrication/gear_profile.h"

#include <gtest/gtest.h>

#include "fabrication/fab_check.h"
#include "fabrication/polygon2d.h"

namespace cogform {
namespace {

// FABRICATION.md 5.11: a 20-tooth, m = 1.5 spur pair with backlash b.
constexpr double kModule = 1.5, kBacklash = 0.2;
constexpr int kTeeth = 20;

Polygon2 Spur(int teeth, double shift = 0) {
  RackCutter c;
  c.module = kModule, c.backlash = kBacklash, c.profile_shift = shift;
  auto o = GenerateSpurOutline(0.5 * kModule * teeth, teeth, c);
  EXPECT_TRUE(o.ok()) << (o.ok() ? "" : o.error().message);
  return o.ok() ? *o : Polygon2{};
}

TEST(GearProfile, ToothThicknessAtThePitchCircleIsHalfThePitchLessHalfTheBacklash) {
  Polygon2 g = Spur(kTeeth);
  double r = 0.5 * kModule * kTeeth;
  for (int k = 0; k < kTeeth; k += 7)
    EXPECT_NEAR(ToothThicknessAt(g, r, 2 * M_PI * k / kTeeth), M_PI * kModule / 2 - kBacklash / 2, 0.01) << "tooth " << k;
  EXPECT_GT(SignedArea(g), 0);
}

TEST(GearProfile, ProfileShiftThickensTheToothByTwoXMTanAlpha) {
  double x = ProfileShiftFor(10);
  EXPECT_NEAR(x, 1 - 10.0 / 17, 1e-12);
  EXPECT_EQ(ProfileShiftFor(20), 0);
  Polygon2 g = Spur(10, x);
  EXPECT_NEAR(ToothThicknessAt(g, 0.5 * kModule * 10, 0),
              M_PI * kModule / 2 - kBacklash / 2 + 2 * x * kModule * std::tan(20 * M_PI / 180), 0.01);
}

TEST(GearProfile, AMeshingPairTurnsWithBacklashAndNeverTouches) {
  Polygon2 a = Spur(kTeeth), b = Spur(kTeeth);
  double r = 0.5 * kModule * kTeeth;
  auto ma = ExtrudeOutline(a, Eigen::Isometry3d::Identity(), -2, 2);
  auto mb = ExtrudeOutline(b, Eigen::Isometry3d::Identity(), -2, 2);
  ASSERT_TRUE(ma.ok() && mb.ok());
  MeshDistance to_a(*ma);
  // b's centre at twice the pitch radius, a space of b facing a's tooth at the pitch point.
  Eigen::Vector3d cb(2 * r, 0, 0);
  double worst = 1e9;
  for (int pose = 0; pose < 720; ++pose) {
    double turn = 2 * M_PI * pose / 720;
    // In a's frame: b turns the other way about its centre as a turns by `turn`.
    Eigen::Isometry3d b_in_a = Eigen::AngleAxisd(-turn, Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(cb) *
                               Eigen::AngleAxisd(-turn + M_PI / kTeeth, Eigen::Vector3d::UnitZ());
    for (const auto& v : mb->vertices) worst = std::min(worst, to_a.Signed(b_in_a * v, 1.0));
  }
  // Centred, each flank keeps half the backlash along the line of action: (b / 2) cos 20 degrees.
  EXPECT_GT(worst, 0.45 * kBacklash);
  EXPECT_LT(worst, 0.55 * kBacklash);
}

TEST(GearProfile, EllipticTeethFollowThePitchEllipseByArcLength) {
  PitchCurve ellipse = PitchCurve::EllipseAboutFocus(6, 0.4);
  int teeth = 11;
  RackCutter c;
  c.module = ellipse.length() / (M_PI * teeth), c.backlash = 0.15;
  auto g = GenerateGearOutline(ellipse, teeth, c);
  ASSERT_TRUE(g.ok()) << g.error().message;
  EXPECT_GT(SignedArea(*g), 0);
  EXPECT_TRUE(Triangulate(*g).ok());
  // An odd count puts a tooth at the periapsis (+x) and a space at the apoapsis (-x).
  double peri = 6 * (1 - 0.4), apo = 6 * (1 + 0.4);
  double tip_at_peri = 0, tip_at_apo = 0;
  for (const auto& p : *g) {
    if (std::abs(p.y()) < 0.2 && p.x() > 0) tip_at_peri = std::max(tip_at_peri, p.x());
    if (std::abs(p.y()) < 0.2 && p.x() < 0) tip_at_apo = std::max(tip_at_apo, -p.x());
  }
  EXPECT_NEAR(tip_at_peri, peri + c.module, 0.1);
  EXPECT_LT(tip_at_apo, apo);
  // A length the teeth do not divide is refused.
  c.module *= 1.01;
  EXPECT_FALSE(GenerateGearOutline(ellipse, teeth, c).ok());
}

}  // namespace
}  // namespace cogform
