#include "model/design.h"

#include <cstring>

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

int Design::UserConstraintOf(int component) const {
  for (size_t i = 0; i < user.size(); ++i)
    if (user[i].component == component) return static_cast<int>(i);
  return -1;
}

}  // namespace cogform
