#pragma once
#include <vector>

namespace cogform {

// Gears are printed at a module from the preferred series of DIN 780 (series 1; ISO 54 gives the
// same values from 1 mm up): the solver moves a free module continuously, and the whole-teeth
// search then picks one of these for every train of meshing gears.
const std::vector<double>& PreferredGearModules();

// The preferred modules in [lo, hi] nearest to m: m itself when it is one of them, else the
// nearest below and the nearest above (either may be missing at the ends of the range); empty
// when no preferred module lies in [lo, hi].
std::vector<double> PreferredModulesAround(double m, double lo, double hi);

bool IsPreferredGearModule(double m);

}  // namespace cogform
