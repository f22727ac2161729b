// Replays files through a fuzz target's entry point without libFuzzer, so that ctest runs the
// seed corpus (and every regression input) with the project's own compiler. A crash, an abort or
// an escaping exception fails the run; the file being read is printed first. One binary serves
// every target (its first argument), so the corpus costs one build rather than one a target.
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz/fuzz_target.h"

int main(int argc, char** argv) {
  if (argc < 3 || !cogform::fuzz::IsTarget(argv[1])) {
    std::fprintf(stderr, "usage: %s TARGET FILE... (TARGET one of: %s)\n", argv[0], cogform::fuzz::TargetNames().c_str());
    return 2;
  }
  const std::string target = argv[1];
  for (int i = 2; i < argc; ++i) {
    std::ifstream in(argv[i], std::ios::binary);
    if (!in) {
      std::fprintf(stderr, "replay: cannot read %s\n", argv[i]);
      return 1;
    }
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::fprintf(stderr, "replay: %s %s (%zu bytes)\n", target.c_str(), argv[i], bytes.size());
    cogform::fuzz::Run(target, reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("replayed %d inputs\n", argc - 2);
  return 0;
}
