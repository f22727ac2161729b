#pragma once
#include <ceres/autodiff_cost_function.h>

#include "util/vec3.h"

namespace cogform {

// A point of part b lies on the axis line of part a, anywhere along it (coaxial axles, a wheel
// flush with an axle end, where the span is settled by another term).
//   q = x_b + d_b * (k * s_b[length_slot] / 2),   k in {-1, 0, 1}
//   r[0..1] = the part of (q - x_a) normal to d_a, in d_a's frame   (mm)
// blocks: x_a (3), d_a (3), x_b (3), d_b (3), s_b (4)
struct PointOnLine {
  double k;
  int length_slot;
  template <typename T>
  bool operator()(const T* xa, const T* da, const T* xb, const T* db, const T* sb, T* r) const {
    T half_b = sb[length_slot] * 0.5;
    T q[3];
    for (int i = 0; i < 3; ++i) q[i] = xb[i] + db[i] * (k * half_b) - xa[i];
    PerpendicularPart(da, q, r);
    return true;
  }
  static ceres::CostFunction* Create(double k, int length_slot) {
    return new ceres::AutoDiffCostFunction<PointOnLine, 2, 3, 3, 3, 3, 4>(new PointOnLine{k, length_slot});
  }
};

}  // namespace cogform
