// One libFuzzer entry point per loader (issue 13): the input is a file's bytes, the loader must
// return a value or an error and never crash, hang or throw. COGFORM_FUZZ_TARGET picks the loader:
//   template     ParseTemplate (a mechanical template, JSON)
//   edit_script  ParseEditScript against DRIVETRAIN
//   design       ParseDesign (a design.json) against DRIVETRAIN
//   segmentation ParseSegmentation against WIND-UP, in a box of a shape
//   session      ParseSessionFile, then its design against DRIVETRAIN (no file it names is opened)
//   mesh_obj, mesh_stl, mesh_ply, mesh_off   ReadMesh of a file with that extension
// Built with clang's -fsanitize=fuzzer,address,undefined by tools/fuzz.sh, and with the project's
// compiler as a replay of the seed corpus in ctest (replay_main.cc).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <fstream>
#include <string>
#include <unistd.h>

#include "io/design_reader.h"
#include "io/edit_script.h"
#include "io/mesh_io.h"
#include "io/segmentation_json.h"
#include "io/session_file.h"
#include "io/template_json.h"
#include "support/shapes.h"

#ifndef COGFORM_FUZZ_TARGET
#error "define COGFORM_FUZZ_TARGET"
#endif
#ifndef COGFORM_SOURCE_DIR
#error "define COGFORM_SOURCE_DIR"
#endif

namespace {

using namespace cogform;

MechanismTemplate Load(const std::string& name) {
  auto loaded = LoadTemplate(std::string(COGFORM_SOURCE_DIR) + "/templates/" + name);
  if (!loaded) {
    std::fprintf(stderr, "fuzz: %s\n", loaded.error().message.c_str());
    std::abort();
  }
  return *loaded;
}

const MechanismTemplate& Drivetrain() {
  static const MechanismTemplate t = Load("drivetrain.json");
  return t;
}

const MechanismTemplate& Windup() {
  static const MechanismTemplate t = Load("windup.json");
  return t;
}

// A placed shape for segmentations to cut: a closed box 200 x 120 x 150 mm on the ground (only
// its triangles are read).
const TargetShape& BoxShape() {
  static const TargetShape shape = [] {
    TargetShape s;
    s.mesh = testing::MakeBox({-100, -60, 0}, {100, 60, 150});
    return s;
  }();
  return shape;
}

// The mesh readers read files: the input goes to one in memory-backed /dev/shm when there is one.
std::string MeshFile(const std::string& extension) {
  static const std::string dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  return dir + "/cogform_fuzz_" + std::to_string(getpid()) + extension;
}

void Run(const std::string& target, const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (target == "template") {
    (void)ParseTemplate(text, "fuzz.json");
  } else if (target == "edit_script") {
    (void)ParseEditScript(text, "fuzz.json", Drivetrain());
  } else if (target == "design") {
    (void)ParseDesign(text, "fuzz.json", Drivetrain());
  } else if (target == "segmentation") {
    (void)ParseSegmentation(text, "fuzz.json", Windup(), BoxShape());
  } else if (target == "session") {
    auto contents = ParseSessionFile(text, "fuzz.json");
    if (contents) (void)ReadSessionState(*contents, "fuzz.json", Drivetrain());
  } else if (target.rfind("mesh_", 0) == 0) {
    std::string path = MeshFile("." + target.substr(5));
    {
      std::ofstream out(path, std::ios::binary);
      out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    (void)ReadMesh(path);
    std::remove(path.c_str());
  } else {
    std::fprintf(stderr, "fuzz: unknown target '%s'\n", target.c_str());
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // An exception escaping a loader is a finding like a crash: let it terminate the run.
  Run(COGFORM_FUZZ_TARGET, data, size);
  return 0;
}
