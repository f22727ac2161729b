#include "model/component_kind.h"

#include <algorithm>

namespace cogform {

const std::vector<ComponentKindInfo>& AllKinds() {
  static const std::vector<ComponentKindInfo> kinds = {
      {ComponentKind::kAxle, "axle", {"radius", "length"}, ProxyShape::kCylinder, "", "cylinder along the axis", "", 0, true},
      {ComponentKind::kSpurGear, "spur_gear", {"pitch_radius", "thickness", "teeth", "module"}, ProxyShape::kCylinder, "",
       "cylinder of the addendum radius", "", 1, true, "rim"},
      {ComponentKind::kBevelGear, "bevel_gear", {"pitch_radius", "thickness", "teeth", "module"}, ProxyShape::kCylinder,
       "all at the middle of the face", "cylinder of the addendum radius round the middle section",
       "TOUCH another bevel gear on a shaft at right angles; `position` is the centre of the middle pitch circle and "
       "`axis` points towards the cone's apex", 1, true, "rim"},
      {ComponentKind::kEllipticGear, "elliptic_gear", {"semi_major", "thickness", "eccentricity", "phase"},
       ProxyShape::kCylinder, "`phase`: rad, of the periapsis in the axis frame",
       "cylinder of radius a (1 + e) about the focus",
       "`position` is the focus it turns about; TOUCH an identical one whose focus is 2a away, in phase", 1, true, "rim"},
      {ComponentKind::kWheel, "wheel", {"radius", "thickness"}, ProxyShape::kCylinder, "", "cylinder", "", 2, true, "rim"},
      {ComponentKind::kPropeller, "propeller", {"radius", "thickness"}, ProxyShape::kCylinder,
       "`radius`: the blade tips; `thickness`: the hub's height", "cylinder swept by the blades",
       "FIX on an axle like a wheel", 6, true, "tip"},
      {ComponentKind::kMotor, "motor", {"radius", "length"}, ProxyShape::kCylinder, "",
       "cylinder; its shaft leaves the face at `position + axis * length/2`", "", 9, false},
      {ComponentKind::kSteering, "steering", {"length", "thickness"}, ProxyShape::kCapsule, "",
       "capsule: a beam turned about a vertical shaft", "", 4, true},
      {ComponentKind::kDrivingDisk, "driving_disk", {"radius", "thickness", "crank_radius", "phase"},
       ProxyShape::kCylinder, "`phase`: rad", "cylinder",
       "FIX on an axle like a wheel; its crank pin sits at `crank_radius` from the centre at angle `phase` in the "
       "disk's axis frame, reaches the disk's mid-plane and sticks out of one face only (its near end within the "
       "disk)", 3, true},
      {ComponentKind::kBar, "bar", {"length", "width"}, ProxyShape::kCapsule, "", "capsule from pin joint to pin joint",
       "each end FIXed to a pin", 5, true, "", "end+"},
      {ComponentKind::kPin, "pin", {"radius", "length"}, ProxyShape::kCylinder, "", "cylinder",
       "a joint of a planar linkage; a pin only one bar hangs on is a pivot fixed in the frame", 8, true},
      {ComponentKind::kRod, "rod", {"length", "width"}, ProxyShape::kCapsule, "", "capsule",
       "a link like a bar (ends on pins) that may also SLIDE through a split board", 5, true, "", "end+"},
      {ComponentKind::kHandle, "handle", {"radius", "length"}, ProxyShape::kCylinder, "", "cylinder",
       "FIX at an end of a bar or rod; where a moving part of the shape is held", 9, true, "", "centre"},
      {ComponentKind::kSplitBoard, "split_board", {"radius", "thickness"}, ProxyShape::kCylinder, "",
       "cylinder (a round plate; its normal is `axis`)", "rods SLIDE through it", 7, false},
      {ComponentKind::kGroundPlane, "ground_plane", {}, ProxyShape::kHalfSpace, "",
       "half-space below the plane through `position` with normal `axis`", "", 9, false},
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
