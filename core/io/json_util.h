// Shared helpers for reading JSON with errors that name the file, the line and the JSON path.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "util/result.h"

namespace cogform {

// The whole file as bytes; what names it in the error ("the template", "the edit script", ...).
Result<std::string> ReadTextFile(const std::string& path, const std::string& what = "the file");

// Parses text; a syntax error names file:line:column.
Result<nlohmann::json> ParseJsonText(const std::string& text, const std::string& source);
Result<nlohmann::json> ReadJsonFile(const std::string& path);

// Writes text to path atomically: a temporary file in the same folder, then rename, so that a
// crash never leaves a half-written file.
Status WriteFileAtomically(const std::string& path, const std::string& text);

// The output folder, made and tried (a file written into it and removed) before any long work:
// an empty name, a file of that name, or a place that cannot be written is an error that says so.
Status PrepareOutputFolder(const std::string& dir);

// The temporary file to write before renaming it onto path: in the same folder (so the rename
// is atomic) and named for this process and call, so that two writers of one path (two exports
// sharing a cache, two test processes) never write into each other's temporary file.
std::string TempSiblingPath(const std::string& path);

}  // namespace cogform
