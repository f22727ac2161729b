// Reading references into a template from JSON (a component id, a parameter name), with the
// error naming the JSON path. Shared by edit scripts and designs.
#pragma once

#include <string>

#include "io/json_util.h"
#include "model/mechanism_template.h"

namespace cogform {

// The index of the component whose id is j; "the template has no component 'x'" otherwise.
Result<int> ReadComponentRef(const JsonReader& r, const MechanismTemplate& t, const nlohmann::json& j,
                             const std::string& path);
// The slot of the scalar named j for a component of this kind.
Result<int> ReadScalarSlot(const JsonReader& r, ComponentKind kind, const nlohmann::json& j, const std::string& path);

}  // namespace cogform
