#include "io/component_ref.h"

namespace cogform {

Result<int> ReadComponentRef(const JsonReader& r, const MechanismTemplate& t, const nlohmann::json& j,
                             const std::string& path) {
  auto id = r.String(j, path);
  if (!id) return id.error();
  int i = t.IndexOf(*id);
  if (i < 0) return r.Fail(path, "the template has no component '" + *id + "'");
  return i;
}

Result<int> ReadScalarSlot(const JsonReader& r, ComponentKind kind, const nlohmann::json& j, const std::string& path) {
  auto name = r.String(j, path);
  if (!name) return name.error();
  int slot = ScalarSlot(kind, *name);
  if (slot < 0) return r.Fail(path, std::string("a ") + KindInfo(kind).name + " has no parameter '" + *name + "'");
  return slot;
}

}  // namespace cogform
