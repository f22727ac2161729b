#include "io/component_ref.h"

#include "model/component_kind.h"

namespace cogform {

Result<int> ReadComponentRef(const MechanismTemplate& t, const JsonField& j) {
  auto id = j.String();
  if (!id) return id.error();
  int i = t.IndexOf(*id);
  if (i < 0) return j.Fail("the template has no component '" + *id + "'");
  return i;
}

Result<int> ReadScalarSlot(ComponentKind kind, const JsonField& j) {
  auto name = j.String();
  if (!name) return name.error();
  int slot = ScalarSlot(kind, *name);
  if (slot < 0) return j.Fail(std::string("a ") + KindInfo(kind).name + " has no parameter '" + *name + "'");
  return slot;
}

}  // namespace cogform
