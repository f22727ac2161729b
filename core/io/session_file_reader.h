// Reading a session file (templates/FORMAT.md, "Session files") without opening what it names:
// the parse step of OpenSessionFile (session_file.h), on its own so that it can be fuzzed.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "io/design_reader.h"
#include "session/session.h"
#include "session/session_state.h"
#include "util/result.h"

namespace cogform {

constexpr const char* kSessionFormat = "cogform-session";
constexpr int kSessionVersion = 1;

// What a session file says, read without opening anything it names: the template and shape paths
// (resolved against the file's folder), the shape options, the shape edit, the design object and
// the view. Errors name the file and the JSON path.
struct SessionFileContents {
  std::string template_path, shape_path;
  SessionOptions options;
  ShapeEdit shape_edit;
  nlohmann::json design, view;
};
Result<SessionFileContents> ParseSessionFile(const std::string& text, const std::string& path);
// The saved state of the design (its values, fixed parameters, fabrication parameters) against
// the template it was made with; as_loaded, when given, gets the design as read (with the shape
// placement it was made in).
Result<SessionState> ReadSessionState(const SessionFileContents& contents, const std::string& path, const MechanismTemplate& t,
                                      LoadedDesign* as_loaded = nullptr);

}  // namespace cogform
