// One libFuzzer entry point per loader (issue 13): the input is a file's bytes, the loader must
// return a value or an error and never crash, hang or throw. The target's name picks the loader
// (COGFORM_FUZZ_TARGET for libFuzzer, the first argument for the replay):
//   template     ParseTemplate (a mechanical template, JSON)
//   edit_script  ParseEditScript against DRIVETRAIN
//   design       ParseDesign (a design.json) against DRIVETRAIN
//   segmentation ParseSegmentation against WIND-UP, in a box of a shape
//   session      ParseSessionFile, then its design against DRIVETRAIN (no file it names is opened)
//   mesh_obj, mesh_stl, mesh_ply, mesh_off   ReadMesh of a file with that extension
// Built with clang's -fsanitize=fuzzer,address,undefined by tools/fuzz.sh, one binary a target, and
// with the project's compiler as one replay of the seed corpus for every target in ctest
// (replay_main.cc).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <fstream>
#include <string>
#include <utility>
#include <unistd.h>

#include "fuzz/fuzz_target.h"
#include "io/design_reader.h"
#include "io/edit_script.h"
#include "io/mesh_io.h"
#include "io/segmentation_json.h"
#include "io/session_file.h"
#include "io/template_json.h"
#include "support/shapes.h"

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

void ReadMeshFile(const std::string& extension, const uint8_t* data, size_t size) {
  std::string path = MeshFile(extension);
  {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  (void)ReadMesh(path);
  std::remove(path.c_str());
}

// Each target's name and what it does with an input.
using Loader = void (*)(const uint8_t* data, size_t size);
std::string Text(const uint8_t* data, size_t size) { return std::string(reinterpret_cast<const char*>(data), size); }
const std::pair<const char*, Loader> kTargets[] = {
    {"template", [](const uint8_t* d, size_t n) { (void)ParseTemplate(Text(d, n), "fuzz.json"); }},
    {"edit_script", [](const uint8_t* d, size_t n) { (void)ParseEditScript(Text(d, n), "fuzz.json", Drivetrain()); }},
    {"design", [](const uint8_t* d, size_t n) { (void)ParseDesign(Text(d, n), "fuzz.json", Drivetrain()); }},
    {"segmentation",
     [](const uint8_t* d, size_t n) { (void)ParseSegmentation(Text(d, n), "fuzz.json", Windup(), BoxShape()); }},
    {"session",
     [](const uint8_t* d, size_t n) {
       auto contents = ParseSessionFile(Text(d, n), "fuzz.json");
       if (contents) (void)ReadSessionState(*contents, "fuzz.json", Drivetrain());
     }},
    {"mesh_obj", [](const uint8_t* d, size_t n) { ReadMeshFile(".obj", d, n); }},
    {"mesh_stl", [](const uint8_t* d, size_t n) { ReadMeshFile(".stl", d, n); }},
    {"mesh_ply", [](const uint8_t* d, size_t n) { ReadMeshFile(".ply", d, n); }},
    {"mesh_off", [](const uint8_t* d, size_t n) { ReadMeshFile(".off", d, n); }},
};

Loader Find(const std::string& target) {
  for (const auto& [name, loader] : kTargets)
    if (target == name) return loader;
  return nullptr;
}

}  // namespace

namespace cogform::fuzz {

bool IsTarget(const std::string& target) { return Find(target) != nullptr; }

std::string TargetNames() {
  std::string names;
  for (const auto& [name, loader] : kTargets) names += (names.empty() ? "" : ", ") + std::string(name);
  return names;
}

void Run(const std::string& target, const uint8_t* data, size_t size) {
  Loader loader = Find(target);
  if (!loader) {
    std::fprintf(stderr, "fuzz: unknown target '%s'\n", target.c_str());
    std::abort();
  }
  loader(data, size);
}

}  // namespace cogform::fuzz

#ifdef COGFORM_FUZZ_TARGET
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // An exception escaping a loader is a finding like a crash: let it terminate the run.
  cogform::fuzz::Run(COGFORM_FUZZ_TARGET, data, size);
  return 0;
}
#endif
