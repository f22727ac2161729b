#include "model/mechanism_template.h"

namespace cogform {

const char* ConnectionTypeName(ConnectionType type) {
  switch (type) {
    case ConnectionType::kFix: return "FIX";
    case ConnectionType::kSlide: return "SLIDE";
    case ConnectionType::kTouch: return "TOUCH";
    case ConnectionType::kParallel: return "PARALLEL";
  }
  return "?";
}

const char* FunctionalTypeName(FunctionalType type) {
  switch (type) {
    case FunctionalType::kParallel: return "parallel";
    case FunctionalType::kPerpendicular: return "perpendicular";
    case FunctionalType::kCoaxial: return "coaxial";
    case FunctionalType::kEqualLinearSpeed: return "equal_linear_speed";
    case FunctionalType::kMidplane: return "midplane";
    case FunctionalType::kEqualScalar: return "equal";
  }
  return "?";
}

int MechanismTemplate::IndexOf(const std::string& id) const {
  for (size_t i = 0; i < components.size(); ++i)
    if (components[i].id == id) return static_cast<int>(i);
  return -1;
}

int MechanismTemplate::ground() const {
  for (size_t i = 0; i < components.size(); ++i)
    if (components[i].kind == ComponentKind::kGroundPlane) return static_cast<int>(i);
  return -1;
}

}  // namespace cogform
