// The one catalogue of connections (paper 4.1.1): every way two component kinds may be joined,
// with the kinds it takes as a and as b, the `at` values it takes, whether it joins the parts
// (joined parts are not checked for collision), what it expands into and how a turn passes
// across it. The loader's refusals, ExpandHardConstraints, the forward simulation's gear trains
// and linkages, and FORMAT.md's table are all read from it; a connection that is in no entry is
// refused with the list of what its type joins.
#pragma once

#include <string>
#include <vector>

#include "model/mechanism_template.h"

namespace cogform {

// Which entry a connection is: ExpandHardConstraints makes each one's terms.
enum class Joint {
  kFixOnAxle, kMotorOnShaft, kSteeringOnShaft, kSlideOnAxle, kSpurMesh, kBevelMesh, kEllipticMesh, kPinOnCrank,
  kHandleAtEnd, kRodThroughBoard, kLinkOnPin, kWheelOnGround, kPinsParallel
};

// How a turn of one part passes to the other (the forward simulation's gear trains).
enum class TurnTransfer {
  kNone,           // not by this connection (a motor's housing; a part that slides; a linkage's joints)
  kWithAxle,       // the part turns with its axle
  kSpurRatio,      // the other way, in the ratio of the teeth (an external mesh)
  kBevelRatio,     // in the ratio of the teeth, both axes towards the apex
  kEllipticRoll,   // the rolling law of two identical elliptic gears (one turn for one turn on average)
  kRollsOnGround,  // a wheel rolls on the ground at the driven wheels' speed
  kLinkage,        // the linkage's closure moves it as the crank turns
};
// In words, for FORMAT.md: "turns with the axle".
const char* TurnTransferWords(TurnTransfer turn);

// Which side of a joint is the shaft the other part turns or slides on (its bore is cut round it).
enum class ShaftSide { kNone, kA, kB };

struct ConnectionRule {
  Joint joint;
  ConnectionType type;
  std::vector<ComponentKind> a, b;
  std::vector<std::string> at;  // the values `at` takes; "" stands for none given
  bool joins = true;            // false: an orientation constraint; the parts still keep d_gap apart
  TurnTransfer turn = TurnTransfer::kNone;
  ShaftSide shaft = ShaftSide::kNone;
  const char* verb;             // "a <verb> b" in messages: "fixed on", "meshing with"
  const char* constraints;      // what it holds, in words (FORMAT.md)
};

// A rule's `at` values: the ones it takes by name, and whether it also takes none.
struct AtValues {
  std::vector<std::string> given;
  bool none = false;
};
AtValues AtValuesOf(const ConnectionRule& rule);

// In FORMAT.md's order.
const std::vector<ConnectionRule>& ConnectionRules();
// The entry a connection of this type between kinds a and b (in this order) is, or null.
const ConnectionRule* FindConnectionRule(ConnectionType type, ComponentKind a, ComponentKind b);
// The entry of a template's connection; null only for one the loader would refuse (a template
// built in code).
const ConnectionRule* RuleOf(const MechanismTemplate& t, const Connection& c);
// Whether a template's connection is that entry.
bool IsJoint(const MechanismTemplate& t, const Connection& c, Joint joint);
// Empty when the connection is possible, otherwise the reason in plain words.
std::string ConnectionProblem(ConnectionType type, ComponentKind a, ComponentKind b, const std::string& at);
// Gears in mesh: printed in contact by design.
bool IsGearMesh(const ConnectionRule& rule);
// The axle a part is FIX or SLIDE on (a mount, a motor's shaft, a steering beam), -1 when none.
int AxleOf(const MechanismTemplate& t, int part);
// Parts FIX or SLIDE on an axle like a wheel (gears, wheels, propellers, disks): they share
// its length (axle capacity) and, FIXed, turn with it.
bool MountsOnAxle(ComponentKind kind);

}  // namespace cogform
