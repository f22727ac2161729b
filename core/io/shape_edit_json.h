// A shape edit as JSON: {"scale": [sx, sy, sz], "slabs": [{"axis": "x", "cut": mm, "amount": mm}]}.
#pragma once

#include <nlohmann/json.hpp>

#include "geometry/shape_edit.h"
#include "io/json_util.h"

namespace cogform {

nlohmann::json ShapeEditToJson(const ShapeEdit& edit);
// path: where the object sits in its file ("shape_edit"), for messages.
Result<ShapeEdit> ParseShapeEdit(const JsonReader& r, const nlohmann::json& j, const std::string& path);

}  // namespace cogform
