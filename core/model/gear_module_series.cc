#include "model/gear_module_series.h"

#include <cmath>

namespace cogform {
namespace {
constexpr double kSame = 1e-9;  // mm: a module this close to a preferred one is that one
}

const std::vector<double>& PreferredGearModules() {
  static const std::vector<double> series = {0.05, 0.06, 0.08, 0.1, 0.12, 0.16, 0.2, 0.25, 0.3, 0.4, 0.5,
                                             0.6,  0.7,  0.8,  0.9, 1.0,  1.25, 1.5, 2.0,  2.5, 3.0, 4.0,
                                             5.0,  6.0,  8.0,  10,  12,   16,   20,  25,   32,  40,  50};
  return series;
}

bool IsPreferredGearModule(double m) {
  for (double v : PreferredGearModules())
    if (std::abs(v - m) <= kSame) return true;
  return false;
}

std::vector<double> PreferredModulesAround(double m, double lo, double hi) {
  double below = NAN, above = NAN;
  for (double v : PreferredGearModules()) {
    if (v < lo - kSame || v > hi + kSame) continue;
    if (std::abs(v - m) <= kSame) return {v};
    if (v < m) below = v;
    if (v > m && std::isnan(above)) above = v;
  }
  std::vector<double> out;
  if (!std::isnan(below)) out.push_back(below);
  if (!std::isnan(above)) out.push_back(above);
  return out;
}

}  // namespace cogform
