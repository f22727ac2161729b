#include "fabrication/fab_options.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "util/text_format.h"

namespace cogform {
namespace {

std::string Mm(double v) { return Printf("%.3g mm", v); }

bool InRange(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

}  // namespace

double FabOptions::VoxelFor(double longest_mm, double d_O) const {
  if (voxel_mm > 0) return voxel_mm;
  double h = 0.25 * std::max(longest_mm, 20.0) / 200.0;
  if (!solid && d_O > 0) h = std::min(h, d_O / 3);
  return std::max(h, 0.02);
}

Status FabOptions::Validate(double h, double d_O, double d_gap, std::vector<std::string>* warnings) const {
  if (!InRange(h, 0.01, 5)) return MakeError("the voxel size must be between 0.01 and 5 mm, not " + Mm(h));
  if (!solid) {
    if (!(d_O > 0)) return MakeError("the shell thickness d_O is " + Mm(d_O) + ": use --solid for a solid body");
    if (h > d_O / 2)
      return MakeError("the voxel size " + Mm(h) + " is too coarse for the shell: d_O = " + Mm(d_O) +
                       " needs at most d_O / 2 = " + Mm(d_O / 2) + " (d_O / 3 = " + Mm(d_O / 3) + " recommended)");
    if (h > d_O / 3 + 1e-12 && warnings)
      warnings->push_back("the voxel size " + Mm(h) + " leaves the shell under 3 voxels thick (d_O = " + Mm(d_O) +
                          "); its thickness may vary by h / 2");
  }
  if (h > d_gap && warnings)
    warnings->push_back("the voxel size " + Mm(h) + " is above d_gap = " + Mm(d_gap) +
                        ": the body's cutaways are accurate to about h / 2");
  if (!InRange(chord_tolerance_mm, 1e-3, 1)) return MakeError("the chord tolerance must be between 0.001 and 1 mm");
  if (!InRange(backlash_mm, 0, 1)) return MakeError("the backlash must be between 0 and 1 mm");
  if (!InRange(press_fit_mm, 0, 0.5)) return MakeError("the press fit must be between 0 and 0.5 mm");
  if (!InRange(wall_mm, 0.2, 10)) return MakeError("the wall must be between 0.2 and 10 mm");
  if (!InRange(strut_mm, 0.5, 20)) return MakeError("the strut width must be between 0.5 and 20 mm");
  if (!InRange(max_strut_mm, 1, 1000)) return MakeError("the longest strut must be between 1 and 1000 mm");
  if (!InRange(adaptivity, 0, 1)) return MakeError("the mesh adaptivity must be between 0 and 1");
  if (!InRange(min_wall_mm, 0, 100)) return MakeError("the thin-wall threshold must be between 0 and 100 mm");
  if (check_density < 1 || check_density > 16) return MakeError("the check density must be between 1 and 16");
  if (split && !(split->normal.norm() > 1e-9 && split->normal.allFinite() && split->point.allFinite()))
    return MakeError("the split plane needs a finite point and a non-zero normal");
  return Ok{};
}

Result<std::optional<SplitPlane>> ParseSplitPlane(const std::string& text) {
  if (text == "off" || text == "none") return std::optional<SplitPlane>();
  auto bad = [&]() {
    return MakeError("--split-plane takes X,Y,Z (a horizontal cut through that point) or X,Y,Z:NX,NY,NZ, in mm, or "
                     "'off', not '" + text + "'");
  };
  // Numbers separated by commas, three or three and three around a colon.
  std::vector<double> v;
  size_t colon = std::string::npos;
  const char* p = text.c_str();
  while (*p) {
    char* end = nullptr;
    double x = std::strtod(p, &end);
    if (end == p || !std::isfinite(x)) return bad();
    v.push_back(x);
    p = end;
    if (*p == ',') ++p;
    else if (*p == ':' && colon == std::string::npos && v.size() == 3) colon = v.size(), ++p;
    else if (*p) return bad();
  }
  SplitPlane plane;
  if (v.size() == 3 && colon == std::string::npos) {
    plane.point = Eigen::Vector3d(v[0], v[1], v[2]);
  } else if (v.size() == 6 && colon == 3) {
    plane.point = Eigen::Vector3d(v[0], v[1], v[2]);
    plane.normal = Eigen::Vector3d(v[3], v[4], v[5]);
  } else {
    return bad();
  }
  if (plane.normal.norm() < 1e-9) return MakeError("--split-plane needs a non-zero normal, not '" + text + "'");
  plane.normal.normalize();
  return std::optional<SplitPlane>(plane);
}

}  // namespace cogform
