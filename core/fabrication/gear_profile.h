// Gear tooth outlines by generation (Litvin, "Noncircular Gears", 2009): a rack cutter of the
// basic profile (pressure angle 20 degrees, dedendum 1.25 m, root fillet 0.38 m) rolls without
// slip along the pitch curve, and the gear is its blank (the pitch curve grown by the addendum)
// less every position of the rack. On a circle this gives involute flanks with their trochoid
// fillets and any undercut; on an ellipse, conjugate teeth of an identical pair. The envelope is
// computed on a fine raster (min of the rack's exact signed distance over the rolling positions)
// and contoured.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "fabrication/polygon2d.h"
#include "util/result.h"

namespace cogform {

// A closed convex pitch curve about the gear's centre of rotation (the origin), counter-
// clockwise, as a dense polyline parametrised by arc length from its first point.
class PitchCurve {
 public:
  static PitchCurve Circle(double radius, int points = 4096);
  // An ellipse turning about a focus (the origin), periapsis on +x: r = a (1 - e^2) / (1 + e cos q).
  static PitchCurve EllipseAboutFocus(double semi_major, double eccentricity, int points = 4096);
  double length() const { return cumulative_.back(); }
  // Point and unit tangent (counter-clockwise) at arc length s (taken modulo the length).
  void At(double s, Eigen::Vector2d* point, Eigen::Vector2d* tangent) const;
  // Signed distance to the curve (negative inside), exact to the polyline.
  double Distance(const Eigen::Vector2d& p) const;
  // |p| less the curve's radius along the same ray: cheap, with the sign of Distance.
  double RadialOffset(const Eigen::Vector2d& p) const;
  const std::vector<Eigen::Vector2d>& points() const { return points_; }

 private:
  std::vector<Eigen::Vector2d> points_;
  std::vector<double> cumulative_;  // arc length at each point; the last entry closes the loop
  std::vector<double> angles_;      // polar angle of each point, increasing, in [a0, a0 + 2 pi)
};

struct RackCutter {
  double module = 1;                           // mm
  double pressure_angle = 20 * M_PI / 180;     // rad
  double addendum = 1.0;                       // the gear's tip, in modules above the pitch curve
  double dedendum = 1.25;                      // the gear's root, in modules below it
  double fillet = 0.38;                        // the cutter's tip radius, in modules
  double profile_shift = 0;                    // x: the rack's reference line x m outside the pitch curve
  double backlash = 0;                         // mm of tooth thickness removed at the pitch curve
};

// The outline of a gear with `teeth` teeth along the curve (the circular pitch is the curve's
// length / teeth, which must match the module: length = pi m teeth within 1e-6), a tooth centred
// at arc length 0. pixel: the raster's cell (mm), m / 50 when 0.
Result<Polygon2> GenerateGearOutline(const PitchCurve& curve, int teeth, const RackCutter& cutter, double pixel = 0);

// A circular gear's outline: one tooth generated in its sector, repeated (teeth must be whole).
Result<Polygon2> GenerateSpurOutline(double radius, int teeth, const RackCutter& cutter, double pixel = 0);
// One tooth of a circular gear of any (possibly fractional, as Tredgold's virtual gear of a bevel)
// number of teeth: the open chain from the space centre at angle -pi / teeth on the root circle,
// over the tooth centred on +x, to the space centre at +pi / teeth.
Result<std::vector<Eigen::Vector2d>> GenerateToothPiece(double radius, double teeth, const RackCutter& cutter,
                                                        double pixel = 0);

// Profile shift for a spur pinion of z teeth: 1 - z / 17 (no undercut at 20 degrees) clamped to
// [0, 0.6]; its mate takes the opposite shift so the centre distance stays m (z1 + z2) / 2.
double ProfileShiftFor(double teeth);

// The tooth thickness of an outline at radius r (mm of arc): the arc inside the outline along the
// circle of radius r around the tooth centred at angle `centre` (rad). For tests and reports.
double ToothThicknessAt(const Polygon2& outline, double radius, double centre);

}  // namespace cogform
