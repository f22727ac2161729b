#include "model/component_kind.h"

#include <algorithm>

namespace cogform {

const std::vector<ComponentKindInfo>& AllKinds() {
  static const std::vector<ComponentKindInfo> kinds = {
      {ComponentKind::kAxle, "axle", {"radius", "length"}, ProxyShape::kCylinder},
      {ComponentKind::kSpurGear, "spur_gear", {"pitch_radius", "thickness", "teeth", "module"}, ProxyShape::kCylinder},
      {ComponentKind::kBevelGear, "bevel_gear", {"pitch_radius", "thickness", "teeth", "module"}, ProxyShape::kCylinder},
      {ComponentKind::kEllipticGear, "elliptic_gear", {"semi_major", "thickness", "eccentricity", "phase"},
       ProxyShape::kCylinder},
      {ComponentKind::kWheel, "wheel", {"radius", "thickness"}, ProxyShape::kCylinder},
      {ComponentKind::kPropeller, "propeller", {"radius", "thickness"}, ProxyShape::kCylinder},
      {ComponentKind::kMotor, "motor", {"radius", "length"}, ProxyShape::kCylinder},
      {ComponentKind::kSteering, "steering", {"length", "thickness"}, ProxyShape::kCapsule},
      {ComponentKind::kDrivingDisk, "driving_disk", {"radius", "thickness", "crank_radius", "phase"}, ProxyShape::kCylinder},
      {ComponentKind::kBar, "bar", {"length", "width"}, ProxyShape::kCapsule},
      {ComponentKind::kPin, "pin", {"radius", "length"}, ProxyShape::kCylinder},
      {ComponentKind::kRod, "rod", {"length", "width"}, ProxyShape::kCapsule},
      {ComponentKind::kHandle, "handle", {"radius", "length"}, ProxyShape::kCylinder},
      {ComponentKind::kSplitBoard, "split_board", {"radius", "thickness"}, ProxyShape::kCylinder},
      {ComponentKind::kGroundPlane, "ground_plane", {}, ProxyShape::kHalfSpace},
  };
  return kinds;
}

const ComponentKindInfo& KindInfo(ComponentKind kind) {
  for (const auto& k : AllKinds())
    if (k.kind == kind) return k;
  return AllKinds().front();
}

std::optional<ComponentKind> KindFromName(const std::string& name) {
  for (const auto& k : AllKinds())
    if (name == k.name) return k.kind;
  return std::nullopt;
}

int ScalarSlot(ComponentKind kind, const std::string& name) {
  const auto& scalars = KindInfo(kind).scalars;
  for (size_t k = 0; k < scalars.size(); ++k)
    if (name == scalars[k]) return static_cast<int>(k);
  return -1;
}


}  // namespace cogform
