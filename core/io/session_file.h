// Session files: what a user saves to carry on later. The template and shape references (paths
// relative to the file's folder when they were given relative), how the shape was placed and
// edited, the fabrication parameters, the design with its user constraints and fixed parameters,
// and a "view" object the GUI owns (the camera), kept as it is. Written atomically.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "io/session_file_reader.h"
#include "session/session.h"

namespace cogform {

nlohmann::json SessionToJson(const Session& session, const nlohmann::json& view);
Status SaveSessionFile(const std::string& path, const Session& session, const nlohmann::json& view);

// Opens the template and the shape the file names and restores the saved state exactly; view
// receives the "view" object (null when absent). Errors name the file and the JSON path.
// store: where the shape's distance field is kept between runs (none: built every time).
Result<std::unique_ptr<Session>> OpenSessionFile(const std::string& path, nlohmann::json* view,
                                                 std::shared_ptr<const SdfGridStore> store = nullptr);

}  // namespace cogform
