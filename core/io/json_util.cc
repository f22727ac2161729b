#include "io/json_util.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace cogform {

namespace {

// Where the text first nests arrays and objects deeper than kMaxJsonDepth, or npos. A linear scan
// (strings and their escapes skipped): nlohmann parses a deep document, but copying or printing
// one recurses once per level, and 100,000 levels overflow the stack (a session's design is
// copied whole).
constexpr int kMaxJsonDepth = 256;

size_t TooDeepAt(const std::string& text) {
  int depth = 0;
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) return i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return std::string::npos;
}

std::string LineAndColumn(const std::string& text, size_t offset) {
  int line = 1, column = 1;
  for (size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') ++line, column = 1;
    else ++column;
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

}  // namespace

Result<nlohmann::json> ParseJsonText(const std::string& text, const std::string& source) {
  if (size_t at = TooDeepAt(text); at != std::string::npos)
    return MakeError(source + ":" + LineAndColumn(text, at) + ": arrays and objects nested more than " +
                     std::to_string(kMaxJsonDepth) + " deep (no cogform file needs more than a few)");
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    size_t offset = std::min(e.byte == 0 ? 0 : e.byte - 1, text.size());
    std::string what = e.what();
    auto pos = what.find("parse error");
    return MakeError(source + ":" + LineAndColumn(text, offset) + ": invalid JSON (" +
                     (pos == std::string::npos ? what : what.substr(pos)) + ")");
  } catch (const nlohmann::json::exception& e) {
    // e.g. a number too large for a double ("1e999"): the parser gives no position for it.
    std::string what = e.what();
    auto pos = what.find("] ");
    return MakeError(source + ": invalid JSON (" + (pos == std::string::npos ? what : what.substr(pos + 2)) + ")");
  }
}

Result<std::string> ReadTextFile(const std::string& path, const std::string& what) {
  // A folder opens as an empty stream on Linux: said for what it is, not read as an empty file.
  std::error_code ec;
  if (path.empty()) return MakeError("no file name given for " + what);
  if (std::filesystem::is_directory(path, ec)) return MakeError(path + ": is a folder, not " + what);
  if (!std::filesystem::exists(path, ec)) return MakeError(path + ": no such file (" + what + ")");
  // A device (/dev/zero, a terminal) would be read without end; a pipe ends and is read.
  if (std::filesystem::is_character_file(path, ec) || std::filesystem::is_block_file(path, ec))
    return MakeError(path + ": is a device, not " + what);
  std::ifstream in(path, std::ios::binary);
  if (!in) return MakeError(path + ": cannot open " + what + " (" + std::strerror(errno) + ")");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Status PrepareOutputFolder(const std::string& dir) {
  if (dir.empty()) return MakeError("the output folder has no name: --out needs a folder name");
  std::error_code ec;
  if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec))
    return MakeError(dir + ": cannot create the output folder: it names a file, not a folder");
  std::filesystem::create_directories(dir, ec);
  if (ec) return MakeError(dir + ": cannot write into the output folder (" + ec.message() + ")");
  const std::string probe = TempSiblingPath(dir + "/.cogform-write-test");
  FILE* f = std::fopen(probe.c_str(), "w");
  if (!f) return MakeError(dir + ": cannot write into the output folder (" + std::strerror(errno) + ")");
  std::fclose(f);
  std::remove(probe.c_str());
  return Ok{};
}

Result<nlohmann::json> ReadJsonFile(const std::string& path) {
  auto text = ReadTextFile(path);
  if (!text) return text.error();
  return ParseJsonText(*text, path);
}

std::string TempSiblingPath(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  return path + ".tmp-" + std::to_string(getpid()) + "-" + std::to_string(counter++);
}

Status WriteFileAtomically(const std::string& path, const std::string& text) {
  std::string tmp = TempSiblingPath(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return MakeError(path + ": cannot write the file");
    out << text;
    out.flush();
    if (!out) {
      out.close();
      std::remove(tmp.c_str());
      return MakeError(path + ": write failed (disk full?)");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    return MakeError(path + ": cannot replace the file");
  }
  return Ok{};
}

}  // namespace cogform
