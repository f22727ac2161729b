// Edit scripts: the same edits a user makes with the mouse, as JSON (format in
// templates/FORMAT.md, "Edit scripts").
#pragma once

#include <string>
#include <vector>

#include "model/mechanism_template.h"
#include "session/edit.h"
#include "util/result.h"

namespace cogform {

Result<std::vector<Edit>> ParseEditScript(const std::string& json_text, const std::string& source,
                                          const MechanismTemplate& t);
Result<std::vector<Edit>> LoadEditScript(const std::string& path, const MechanismTemplate& t);

}  // namespace cogform
