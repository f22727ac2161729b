// A shape edit as JSON: {"scale": [sx, sy, sz], "slabs": [{"axis": "x", "cut": mm, "amount": mm}]}.
#pragma once

#include <nlohmann/json.hpp>

#include "geometry/shape_edit.h"
#include "io/json_field.h"

namespace cogform {

nlohmann::json ShapeEditToJson(const ShapeEdit& edit);
Result<ShapeEdit> ParseShapeEdit(const JsonField& j);

}  // namespace cogform
