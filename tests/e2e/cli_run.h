// Runs the cogform CLI built with the tests, for the end-to-end tests: its exit code and all it
// printed (stdout and stderr together).
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace cogform_e2e {

struct CliRun {
  int code;
  std::string output;  // stdout and stderr
};

inline CliRun Cli(const std::string& args) {
  std::string cmd = std::string(COGFORM_CLI) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (pipe && fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  int status = pipe ? pclose(pipe) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace cogform_e2e
