#include "model/connection_catalogue.h"

#include <algorithm>

#include "util/text_format.h"

namespace cogform {
namespace {

using K = ComponentKind;
using T = ConnectionType;
using J = Joint;
using Turn = TurnTransfer;

const std::vector<ComponentKind> kMounts = {K::kSpurGear, K::kBevelGear,  K::kEllipticGear,
                                            K::kWheel,    K::kPropeller, K::kDrivingDisk};
const std::vector<ComponentKind> kLinks = {K::kBar, K::kRod};

constexpr int kTypeCount = 4;
int KindCount() { return static_cast<int>(AllKinds().size()); }

// Rule indices by (type, a, b); -1 where no rule is.
const std::vector<int>& RuleIndex() {
  static const std::vector<int> index = [] {
    const int n = KindCount();
    std::vector<int> out(kTypeCount * n * n, -1);
    const auto& rules = ConnectionRules();
    for (size_t r = 0; r < rules.size(); ++r)
      for (ComponentKind a : rules[r].a)
        for (ComponentKind b : rules[r].b)
          out[(static_cast<int>(rules[r].type) * n + static_cast<int>(a)) * n + static_cast<int>(b)] = static_cast<int>(r);
    return out;
  }();
  return index;
}

std::string Quoted(ComponentKind k) { return std::string("'") + KindInfo(k).name + "'"; }

// "'spur_gear', 'wheel' or 'propeller'"
std::string KindList(const std::vector<ComponentKind>& kinds) {
  std::vector<std::string> names;
  for (ComponentKind k : kinds) names.push_back(Quoted(k));
  return JoinWords(names, " or ");
}

// What a rule's `at` may be, as the end of a sentence: "takes at = \"end+\" or \"end-\", or none".
std::string AtWords(const ConnectionRule& rule) {
  AtValues at = AtValuesOf(rule);
  if (at.given.empty()) return "takes no 'at'";
  for (auto& v : at.given) v = "\"" + v + "\"";
  return "takes at = " + JoinWords(at.given, " or ") + (at.none ? ", or none" : "");
}

}  // namespace

const std::vector<ConnectionRule>& ConnectionRules() {
  static const std::vector<ConnectionRule> rules = {
      {J::kFixOnAxle, T::kFix, kMounts, {K::kAxle}, {"", "end+", "end-"}, true, Turn::kWithAxle, ShaftSide::kB, "fixed on",
       "axes parallel; centre on the axle's line, whole thickness within its length; `\"at\": \"end+\"` / `\"end-\"` "
       "makes it flush with that end instead"},
      {J::kMotorOnShaft, T::kFix, {K::kMotor}, {K::kAxle}, {""}, true, Turn::kNone, ShaftSide::kNone, "fixed on",
       "axes parallel; the motor's shaft face on the axle's line, within its length"},
      {J::kSteeringOnShaft, T::kFix, {K::kSteering}, {K::kAxle}, {"center", "end+", "end-"}, true, Turn::kNone,
       ShaftSide::kB, "fixed on",
       "`\"at\": \"center\"`: beam across the shaft, its centre on the shaft; `\"end+\"`/`\"end-\"`: the beam's end "
       "carries the axle (parallel, on its line)"},
      {J::kSlideOnAxle, T::kSlide, kMounts, {K::kAxle}, {""}, true, Turn::kNone, ShaftSide::kB, "sliding on",
       "as FIX without `at`: the part may slide along the axle"},
      {J::kSpurMesh, T::kTouch, {K::kSpurGear}, {K::kSpurGear}, {""}, true, Turn::kSpurRatio, ShaftSide::kNone, "meshing with",
       "axes parallel, coplanar, centre distance = sum of pitch radii, same module"},
      {J::kBevelMesh, T::kTouch, {K::kBevelGear}, {K::kBevelGear}, {""}, true, Turn::kBevelRatio, ShaftSide::kNone,
       "meshing with",
       "axes at right angles, each pointing to the shared apex of the pitch cones (each centre the other's pitch "
       "radius short of it), same module"},
      {J::kEllipticMesh, T::kTouch, {K::kEllipticGear}, {K::kEllipticGear}, {""}, true, Turn::kEllipticRoll,
       ShaftSide::kNone, "meshing with",
       "axes parallel, coplanar, foci a major axis (2a) apart, the same a and e, and in phase: a's contact angle "
       "alpha from its periapsis and b's beta from its apoapsis satisfy tan(beta/2) = -k tan(alpha/2), "
       "k = (1 - e)/(1 + e)"},
      {J::kPinOnCrank, T::kFix, {K::kPin}, {K::kDrivingDisk}, {"crank"}, true, Turn::kLinkage, ShaftSide::kA, "fixed on",
       "`\"at\": \"crank\"`: the pin parallel to the disk's axis, through its crank point (crank radius and phase), "
       "and reaching the disk's mid-plane; it may stick out on one side only"},
      {J::kHandleAtEnd, T::kFix, {K::kHandle}, kLinks, {"end+", "end-"}, true, Turn::kLinkage, ShaftSide::kNone, "fixed on",
       "`\"at\": \"end+\"` / `\"end-\"`: the handle's centre at that end; a pin through that end counts as connected "
       "to the handle (they are not checked for collision)"},
      {J::kRodThroughBoard, T::kSlide, {K::kRod}, {K::kSplitBoard}, {""}, true, Turn::kLinkage, ShaftSide::kA,
       "sliding through",
       "a slider: the rod along the board's normal, its line through the plate inside the rim (less half the "
       "rod's width), the rod still spanning the plate"},
      {J::kLinkOnPin, T::kFix, kLinks, {K::kPin}, {"end+", "end-"}, true, Turn::kLinkage, ShaftSide::kB, "fixed on",
       "`\"at\": \"end+\"` / `\"end-\"`: that end of the bar on the pin's axis, within its length, the bar normal to "
       "the pin"},
      {J::kWheelOnGround, T::kTouch, {K::kWheel}, {K::kGroundPlane}, {""}, true, Turn::kRollsOnGround, ShaftSide::kNone,
       "touching",
       "the axle parallel to the ground, the rim resting on it"},
      {J::kPinsParallel, T::kParallel, {K::kPin}, {K::kPin}, {""}, false, Turn::kNone, ShaftSide::kNone, "parallel to",
       "the two pins stay parallel: the pins of one planar linkage (a pin between two links that lie parallel "
       "could otherwise tilt about them, and the motion would leave the plane)"},
  };
  return rules;
}

const char* TurnTransferWords(TurnTransfer turn) {
  switch (turn) {
    case Turn::kNone: return "none";
    case Turn::kWithAxle: return "turns with the axle";
    case Turn::kSpurRatio: return "b turns the other way, by teeth a / teeth b";
    case Turn::kBevelRatio: return "b turns by teeth a / teeth b";
    case Turn::kEllipticRoll: return "b follows the rolling law: one turn for one turn on average";
    case Turn::kRollsOnGround: return "the wheel rolls at the driven wheels' ground speed";
    case Turn::kLinkage: return "moved by the linkage as its crank turns";
  }
  return "";
}

const ConnectionRule* FindConnectionRule(ConnectionType type, ComponentKind a, ComponentKind b) {
  const int n = KindCount();
  // A kind without its entry in AllKinds (a new enum value half added) is in no rule.
  if (static_cast<int>(a) >= n || static_cast<int>(b) >= n || static_cast<int>(type) >= kTypeCount) return nullptr;
  const int r = RuleIndex()[(static_cast<int>(type) * n + static_cast<int>(a)) * n + static_cast<int>(b)];
  return r < 0 ? nullptr : &ConnectionRules()[r];
}

const ConnectionRule* RuleOf(const MechanismTemplate& t, const Connection& c) {
  const int n = static_cast<int>(t.components.size());
  if (c.a < 0 || c.b < 0 || c.a >= n || c.b >= n) return nullptr;
  return FindConnectionRule(c.type, t.components[c.a].kind, t.components[c.b].kind);
}

bool IsJoint(const MechanismTemplate& t, const Connection& c, Joint joint) {
  const ConnectionRule* rule = RuleOf(t, c);
  return rule && rule->joint == joint;
}

std::string ConnectionProblem(ConnectionType type, ComponentKind a, ComponentKind b, const std::string& at) {
  const std::string name = ConnectionTypeName(type);
  const ConnectionRule* rule = FindConnectionRule(type, a, b);
  if (!rule) {
    std::string why = "a " + name + " connection between " + Quoted(a) + " and " + Quoted(b) + " is not possible";
    if (FindConnectionRule(type, b, a))
      return why + " in this order: make " + Quoted(b) + " a and " + Quoted(a) + " b";
    std::string joins;
    for (const auto& r : ConnectionRules())
      if (r.type == type) joins += (joins.empty() ? "" : "; ") + KindList(r.a) + " to " + KindList(r.b);
    return why + " (" + name + " joins " + joins + ")";
  }
  if (std::find(rule->at.begin(), rule->at.end(), at) != rule->at.end()) return "";
  return name + " of a " + Quoted(a) + " to a " + Quoted(b) + " " + AtWords(*rule) +
         (at.empty() ? "" : ", not \"" + at + "\"");
}

int AxleOf(const MechanismTemplate& t, int part) {
  for (const auto& c : t.connections) {
    if (c.a != part) continue;
    const ConnectionRule* rule = RuleOf(t, c);
    if (rule && (rule->joint == J::kFixOnAxle || rule->joint == J::kSlideOnAxle || rule->joint == J::kMotorOnShaft ||
                 rule->joint == J::kSteeringOnShaft))
      return c.b;
  }
  return -1;
}

AtValues AtValuesOf(const ConnectionRule& rule) {
  AtValues out;
  for (const auto& v : rule.at) {
    if (v.empty()) out.none = true;
    else out.given.push_back(v);
  }
  return out;
}

bool IsGearMesh(const ConnectionRule& rule) {
  return rule.turn == Turn::kSpurRatio || rule.turn == Turn::kBevelRatio || rule.turn == Turn::kEllipticRoll;
}

bool MountsOnAxle(ComponentKind kind) {
  // The kinds the fix-on-axle entry takes: the one list a new kind that mounts is added to.
  static const std::vector<ComponentKind>& mounts =
      std::find_if(ConnectionRules().begin(), ConnectionRules().end(), [](const ConnectionRule& r) {
        return r.joint == J::kFixOnAxle;
      })->a;
  return std::find(mounts.begin(), mounts.end(), kind) != mounts.end();
}

}  // namespace cogform
