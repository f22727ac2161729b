// An increasing, continuous, piecewise-linear map of one coordinate: what a shape edit (a scale,
// then slab stretches, paper 6.2) does to each axis on its own. The edit's mesh, and the distance
// field of the edited shape taken through the loaded shape's field, are made from the same maps.
#pragma once

#include <vector>

#include "util/scalar.h"

namespace cogform {

class AxisMap {
 public:
  AxisMap() = default;  // the identity
  // v -> factor * v (factor > 0).
  static AxisMap Scale(double factor);
  // The identity up to `at`, then slope `factor` (> 0) beyond it.
  static AxisMap StretchBeyond(double at, double factor);

  // This map, then `next`: v -> next(this(v)).
  AxisMap Then(const AxisMap& next) const;
  AxisMap Inverse() const;

  template <typename T>
  T operator()(const T& v) const {
    const double s = ScalarOf(v);
    size_t i = 0;
    while (i + 1 < knots_.size() && knots_[i + 1].x <= s) ++i;
    const Knot& k = knots_[i];
    // Left of the first knot the map goes on with the left end's slope.
    const double slope = s < k.x ? left_slope_ : slopes_[i];
    return T(k.y) + (v - T(k.x)) * slope;
  }

  double min_slope() const;
  double max_slope() const;
  bool is_identity() const;

 private:
  struct Knot {
    double x, y;
  };
  void Finish();  // the slopes of the segments from the knots and the end slopes
  std::vector<Knot> knots_ = {{0, 0}};  // x and y increasing
  double left_slope_ = 1, right_slope_ = 1;
  std::vector<double> slopes_ = {1};  // slopes_[i]: from knot i to knot i + 1 (the last: right_slope_)
};

}  // namespace cogform
