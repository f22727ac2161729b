// Loading mechanical templates from JSON (format: templates/FORMAT.md). Every problem is
// reported with the file and the JSON path; nothing in a template can crash the loader.
#pragma once

#include <string>

#include "io/json_field.h"
#include "model/mechanism_template.h"
#include "util/result.h"

namespace cogform {

Result<MechanismTemplate> LoadTemplate(const std::string& path);
// The fabrication object (shell_thickness, min_gap, min_teeth, gear_module; none negative) over
// defaults, for templates and session files.
Result<FabricationParameters> ParseFabrication(const JsonField& f, FabricationParameters defaults);
Result<MechanismTemplate> ParseTemplate(const std::string& json_text, const std::string& source);

}  // namespace cogform
