#pragma once
#include <ceres/autodiff_cost_function.h>

#include "model/component_kind.h"

namespace cogform {

// FIX of a handle (where a moving part of the shape is held) to an end of a bar or a rod:
//   r = x_h - (x_b + k L_b / 2 d_b),   k = +1 (end+) or -1 (end-)       (mm)
// blocks: x_b (3), d_b (3), s_b (4: length, width), x_h (3)
struct HandleAtEnd {
  double end;
  template <typename T>
  bool operator()(const T* xb, const T* db, const T* sb, const T* xh, T* r) const {
    for (int k = 0; k < 3; ++k) r[k] = xh[k] - (xb[k] + db[k] * (end * sb[slot::kBarLength] * 0.5));
    return true;
  }
  static ceres::CostFunction* Create(double end) {
    return new ceres::AutoDiffCostFunction<HandleAtEnd, 3, 3, 3, 4, 3>(new HandleAtEnd{end});
  }
};

}  // namespace cogform
