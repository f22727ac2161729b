#include "model/design.h"

#include <cstring>

#include "model/connection_catalogue.h"

namespace cogform {

bool SameStates(const std::vector<ComponentState>& a, const std::vector<ComponentState>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(ComponentState)) == 0;
}

Design Design::FromTemplate(const MechanismTemplate& t) {
  Design design;
  for (const auto& c : t.components) {
    ComponentState s;
    for (int k = 0; k < 3; ++k) s.x[k] = c.position[k], s.d[k] = c.axis[k];
    for (int k = 0; k < kScalarCount; ++k) s.s[k] = c.scalars[k];
    design.parts.push_back(s);
  }
  return design;
}

bool HasWholeTeeth(const MechanismTemplate& t, const Design& d) {
  for (size_t i = 0; i < t.components.size(); ++i)
    if (IsGear(t.components[i].kind) && !IsWholeTeeth(d.parts[i].s[slot::kTeeth])) return false;
  return true;
}

int FreeFace(const MechanismTemplate& t, const Design& d, int i) {
  int face = 0;
  for (const auto& c : t.connections) {
    if (c.a != i || !(IsJoint(t, c, Joint::kFixOnAxle) || IsJoint(t, c, Joint::kSlideOnAxle))) continue;
    if (c.at != "end+" && c.at != "end-") return 0;  // an axle through the part: both faces are held
    const double along = d.axis(i).dot(d.axis(c.b)) * (c.at == "end+" ? 1 : -1);
    if (along == 0 || face != 0) return 0;  // at the ends of two axles: nothing is free
    face = along > 0 ? 1 : -1;
  }
  return face;
}

int Design::UserConstraintOf(int component) const {
  for (size_t i = 0; i < user.size(); ++i)
    if (user[i].component == component) return static_cast<int>(i);
  return -1;
}

}  // namespace cogform
