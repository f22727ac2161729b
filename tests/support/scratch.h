// Scratch files of one test process: a folder of its own under the system's temporary folder,
// removed when the process ends. ctest runs tests side by side, each in its own process, and two
// clones' CI may share one machine: a fixed name under /tmp let one test read another's
// half-written file.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

namespace cogform::testing {

class ScratchFolder {
 public:
  static const std::filesystem::path& Path() {
    static ScratchFolder folder;
    return folder.path_;
  }

 private:
  ScratchFolder()
      : path_(std::filesystem::temp_directory_path() / ("cogform-test-" + std::to_string(getpid()))) {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
    std::filesystem::create_directories(path_);
  }
  ~ScratchFolder() {
    std::error_code ec;
    if (!std::getenv("COGFORM_KEEP_SCRATCH")) std::filesystem::remove_all(path_, ec);
  }
  std::filesystem::path path_;
};

// A path for a scratch file or folder called name, private to this process.
inline std::string ScratchPath(const std::string& name) { return (ScratchFolder::Path() / name).string(); }

}  // namespace cogform::testing
