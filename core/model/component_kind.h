// The component types cogform knows, and the meaning of each component's parameter blocks.
// Every component owns three Ceres parameter blocks: position x (3, mm), axis d (3, unit, on a
// sphere manifold) and kScalarCount type scalars s (mm, teeth, ...). Unused scalars are constant.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "util/scalar.h"

namespace cogform {

constexpr int kScalarCount = 4;

enum class ComponentKind {
  kAxle, kSpurGear, kBevelGear, kEllipticGear, kWheel, kPropeller, kMotor, kSteering, kDrivingDisk, kBar, kPin,
  kRod, kHandle, kSplitBoard, kGroundPlane
};

// Spur and bevel gears share their scalars (pitch radius, thickness, teeth, module) and mount.
inline bool IsGear(ComponentKind k) { return k == ComponentKind::kSpurGear || k == ComponentKind::kBevelGear; }
// Bars and rods are the links of planar linkages: scalars length and width, ends on pins; a rod
// may also slide through a split board.
inline bool IsLink(ComponentKind k) { return k == ComponentKind::kBar || k == ComponentKind::kRod; }
// Kinds with a `phase` scalar (slot::kPhase): an angle about the axis, in PhaseFrame.
inline bool HasPhase(ComponentKind k) { return k == ComponentKind::kDrivingDisk || k == ComponentKind::kEllipticGear; }

// The collision and containment proxy of a kind.
enum class ProxyShape { kCylinder, kCapsule, kHalfSpace };

// The catalogue of kinds: one entry per kind, FORMAT.md's table made from it (catalogue_tables.h).
struct ComponentKindInfo {
  ComponentKind kind;
  const char* name;
  std::vector<const char*> scalars;  // names of the used scalars, in slot order
  ProxyShape proxy;
  const char* scalar_notes = "";     // what the scalars mean where their names do not say
  const char* proxy_words = "";      // the proxy for collision and containment, in words
  const char* notes = "";            // what a template author must know: how it connects, where it sits
  int name_rank = 9;                 // a printed part is named after its member of the lowest rank (shafts first)
  bool simulated = false;            // the forward simulation can move it
  const char* spin_trace = "";       // the point traced while it spins ("rim", "tip"), "" for none
  const char* linkage_trace = "";    // the point traced while a linkage carries it ("end+", "centre")
};

const ComponentKindInfo& KindInfo(ComponentKind kind);
std::optional<ComponentKind> KindFromName(const std::string& name);
const std::vector<ComponentKindInfo>& AllKinds();
// The slot of a kind's scalar by name ("teeth" -> 2 for a spur gear), -1 when it has none.
int ScalarSlot(ComponentKind kind, const std::string& name);

// Scalar slots by meaning, shared by the constraint functors.
namespace slot {
constexpr int kRadius = 0;      // axle, wheel, motor radius, propeller tip radius; gear pitch radius (mm)
constexpr int kLength = 1;      // axle and motor length, gear, wheel and propeller thickness (mm)
constexpr int kTeeth = 2;       // gear teeth (continuous while solving)
constexpr int kModule = 3;      // gear module (mm per tooth)
constexpr int kBeamLength = 0;  // steering beam length (mm)
constexpr int kBeamWidth = 1;   // steering beam thickness (mm)
constexpr int kBarLength = 0;   // bar length, pin joint to pin joint (mm)
constexpr int kBarWidth = 1;    // bar thickness (mm)
constexpr int kCrankRadius = 2; // driving disk: where its crank pin sits (mm)
constexpr int kPhase = 3;       // driving disk: the angle of its crank pin; elliptic gear: of its periapsis (rad)
constexpr int kSemiMajor = 0;   // elliptic gear: semi-major axis a (mm); it turns about a focus
constexpr int kEccentricity = 2;  // elliptic gear: e in [0, 1)
}  // namespace slot

// Proxy dimensions: the radius and the half length along the axis (mm). For a capsule the half
// length is that of its core segment.
template <typename T>
void ProxyDimensions(ComponentKind kind, const T* s, T* radius, T* half_length) {
  switch (kind) {
    case ComponentKind::kSpurGear:
    case ComponentKind::kBevelGear:  // a cylinder round the middle section's addendum circle
      *radius = s[slot::kRadius] + s[slot::kModule];  // addendum circle
      *half_length = s[slot::kLength] * 0.5;
      return;
    case ComponentKind::kEllipticGear:  // about its focus the far vertex is a (1 + e) away
      *radius = s[slot::kSemiMajor] * (1.0 + s[slot::kEccentricity]);
      *half_length = s[slot::kLength] * 0.5;
      return;
    case ComponentKind::kSteering:
    case ComponentKind::kBar:
    case ComponentKind::kRod:
      *radius = s[slot::kBeamWidth] * 0.5;
      *half_length = s[slot::kBeamLength] * 0.5;
      return;
    default:
      *radius = s[slot::kRadius];
      *half_length = s[slot::kLength] * 0.5;
  }
}

}  // namespace cogform
