#pragma once
#include <ceres/autodiff_cost_function.h>

#include "util/vec3.h"

namespace cogform {

// A point of part b lies on the axis line of part a, within a's length (FIX, SLIDE, motor
// shafts, beam ends). The point is q = x_b + d_b * (k * s_b[length_slot] / 2) + d_b * offset,
// k in {-1, 0, 1}; margin keeps q that far (mm) from a's ends.
//   r[0..1] = the part of (q - x_a) normal to d_a, in d_a's frame  (mm)
//   r[2]    = min(s_a[1]/2 - margin - ((q - x_a) . d_a), 0)       (mm)
//   r[3]    = min(s_a[1]/2 - margin + ((q - x_a) . d_a), 0)       (mm)
// blocks: x_a (3), d_a (3), s_a (4), x_b (3), d_b (3), s_b (4)
struct PointOnAxis {
  double k;
  int length_slot;
  double margin_fraction;  // of b's half length, e.g. 1 to keep all of b's thickness on a
  double slack;            // the solver aims this far inside the span (see constraint_term.h)
  template <typename T>
  bool operator()(const T* xa, const T* da, const T* sa, const T* xb, const T* db, const T* sb,
                  T* r) const {
    T half_b = sb[length_slot] * 0.5;
    T q[3];
    for (int i = 0; i < 3; ++i) q[i] = xb[i] + db[i] * (k * half_b) - xa[i];
    PerpendicularPart(da, q, r);
    T t = Dot3(q, da);
    T room = sa[1] * 0.5 - half_b * margin_fraction - slack;
    r[2] = Hinge(room - t);
    r[3] = Hinge(room + t);
    return true;
  }
  static ceres::CostFunction* Create(double k, int length_slot, double margin_fraction, double slack = 0) {
    return new ceres::AutoDiffCostFunction<PointOnAxis, 4, 3, 3, 4, 3, 3, 4>(
        new PointOnAxis{k, length_slot, margin_fraction, slack});
  }
};

}  // namespace cogform
