// Reading references into a template from JSON (a component id, a parameter name), with the
// error naming the JSON path. Shared by edit scripts and designs.
#pragma once

#include "io/json_field.h"
#include "model/mechanism_template.h"

namespace cogform {

// The index of the component whose id is j; "the template has no component 'x'" otherwise.
Result<int> ReadComponentRef(const MechanismTemplate& t, const JsonField& j);
// The slot of the scalar named j for a component of this kind.
Result<int> ReadScalarSlot(ComponentKind kind, const JsonField& j);

}  // namespace cogform
