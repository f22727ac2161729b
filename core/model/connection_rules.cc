#include "model/connection_rules.h"

namespace cogform {

std::string ConnectionProblem(ConnectionType type, ComponentKind a, ComponentKind b,
                              const std::string& at) {
  using K = ComponentKind;
  std::string pair = std::string("a ") + ConnectionTypeName(type) + " connection between '" +
                     KindInfo(a).name + "' and '" + KindInfo(b).name + "' is not possible";
  bool mountable = IsGear(a) || a == K::kEllipticGear || a == K::kWheel || a == K::kPropeller || a == K::kDrivingDisk;
  switch (type) {
    case ConnectionType::kFix:
      // Planar linkages: a pin on a driving disk's crank, a bar's end on a pin.
      if (a == K::kPin && b == K::kDrivingDisk)
        return at == "crank" ? "" : "FIX of a pin to a driving disk takes at = \"crank\"";
      if (a == K::kHandle && IsLink(b))
        return at == "end+" || at == "end-" ? "" : "FIX of a handle takes at = \"end+\" or \"end-\" (the end of the bar or rod that holds it)";
      if (IsLink(a) && b == K::kPin)
        return at == "end+" || at == "end-" ? "" : "FIX of a bar to a pin takes at = \"end+\" or \"end-\" (which end is on the pin)";
      if (b != K::kAxle) return pair + " (FIX mounts a part on an axle: b must be the axle)";
      if (mountable) {
        if (!at.empty() && at != "end+" && at != "end-") return "FIX of a " + std::string(KindInfo(a).name) + " takes at = \"end+\" or \"end-\"";
        return "";
      }
      if (a == K::kMotor) return at.empty() ? "" : "FIX of a motor to its shaft takes no 'at'";
      if (a == K::kSteering) {
        if (at != "center" && at != "end+" && at != "end-") return "FIX of a steering beam needs at = \"center\", \"end+\" or \"end-\"";
        return "";
      }
      return pair;
    case ConnectionType::kSlide:
      if (b == K::kAxle && mountable && at.empty()) return "";
      if (a == K::kRod && b == K::kSplitBoard && at.empty()) return "";
      return pair + " (SLIDE lets a gear or wheel slide along an axle, or a rod through a split board)";
    case ConnectionType::kTouch:
      if ((IsGear(a) || a == K::kEllipticGear) && a == b) return "";
      if (a == K::kWheel && b == K::kGroundPlane) return "";
      return pair + " (TOUCH is spur-spur, bevel-bevel, elliptic-elliptic or wheel-ground_plane)";
    case ConnectionType::kParallel:
      if (a == K::kPin && b == K::kPin) return at.empty() ? "" : "PARALLEL takes no 'at'";
      return pair + " (PARALLEL keeps two pins of one linkage parallel)";
  }
  return pair;
}

}  // namespace cogform
