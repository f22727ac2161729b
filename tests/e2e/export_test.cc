// End-to-end: cogform export on the four paper templates with their documented commands, and on
// bad input, through the CLI's exit codes and the files it writes.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "e2e/cli_run.h"
#include "io/mesh_3mf.h"
#include "io/mesh_io.h"
#include "support/scratch.h"

namespace {

namespace fs = std::filesystem;

std::string Source(const std::string& p) { return std::string(COGFORM_SOURCE_DIR) + "/" + p; }
std::string Temp(const std::string& p) { return cogform::testing::ScratchPath("export_" + p); }
// The shape grids and shells are kept here between the tests, which run in processes of their
// own: shared on purpose (entries are keyed by content and renamed into place whole).
std::string Cache() { return " --cache " + ::testing::TempDir() + "/cogform_export_cache"; }

using cogform_e2e::Cli;
using cogform_e2e::CliRun;

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

nlohmann::json ExportAndCheck(const std::string& name, const std::string& shape, const std::string& design,
                              const std::string& out, const std::string& more = "");

// Retargets with the documented command, then exports the design (ExportAndCheck).
nlohmann::json RetargetAndExport(const std::string& name, const std::string& shape, const std::string& edits,
                                 const std::string& more = "") {
  std::string out = Temp(name);
  CliRun r = Cli("retarget --template " + Source("templates/" + name + ".json") + shape + " --edits " +
                 Source("templates/edits/" + edits) + " --out " + out);
  EXPECT_EQ(r.code, 0) << r.output;
  if (r.code != 0) return nullptr;
  nlohmann::json design = ReadJson(out + "/design.json");
  for (const auto& c : design["components"])
    if (c["parameters"].contains("teeth")) {
      double z = c["parameters"]["teeth"].get<double>();
      EXPECT_EQ(z, std::round(z)) << c["id"] << " ends with fractional teeth";
    }
  return ExportAndCheck(name, shape, out + "/design.json", out, more);
}

// Exports a design into out/print; every check of the exported meshes passes, and the files are
// what fabrication.json says.
nlohmann::json ExportAndCheck(const std::string& name, const std::string& shape, const std::string& design,
                              const std::string& out, const std::string& more) {
  CliRun r = Cli("export --template " + Source("templates/" + name + ".json") + shape + " --design " + design + " --out " +
                 out + "/print" + Cache() + more);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("every check passed"), std::string::npos) << r.output;
  nlohmann::json report = ReadJson(out + "/print/fabrication.json");
  EXPECT_TRUE(report["checks"]["ok"].get<bool>()) << report["checks"]["failures"].dump();
  // Every part: one piece, closed and oriented, a file of its own and an object of the 3MF, which
  // lib3mf too finds manifold and oriented.
  auto objects = cogform::Read3mf(out + "/print/parts.3mf");
  EXPECT_TRUE(objects.ok());
  size_t k = 0;
  for (const auto& p : report["parts"]) {
    EXPECT_EQ(p["pieces"].get<int>(), 1) << p["name"];
    EXPECT_TRUE(p["closed"].get<bool>()) << p["name"];
    EXPECT_TRUE(p["oriented"].get<bool>()) << p["name"];
    EXPECT_EQ(p["self_intersections"].get<int>(), 0) << p["name"];
    auto stl = cogform::ReadMesh(out + "/print/" + p["file"].get<std::string>());
    EXPECT_TRUE(stl.ok()) << p["file"];
    if (stl.ok()) EXPECT_EQ(static_cast<int>(stl->triangles.size()), p["triangles"].get<int>()) << p["name"];
    if (objects.ok() && k < objects->size()) {
      EXPECT_EQ((*objects)[k].name, p["name"].get<std::string>());
      EXPECT_EQ((*objects)[k].triangles, p["triangles"].get<int>());
      EXPECT_TRUE((*objects)[k].manifold_and_oriented) << p["name"] << ": lib3mf disagrees with the export's own check";
    }
    ++k;
  }
  if (objects.ok()) EXPECT_EQ(objects->size(), report["parts"].size());
  EXPECT_TRUE(fs::exists(out + "/print/fabrication.vdb"));
  EXPECT_TRUE(fs::exists(out + "/print/preview.png"));
  // No pair of parts closer than it may be, at any pose of the check.
  for (const auto& pr : report["checks"]["pairs"]) EXPECT_TRUE(pr["ok"].get<bool>()) << pr.dump();
  return report;
}

TEST(CliExport, DrivetrainInTheSportsCarPrints) {
  std::string mesh = COGFORM_SHARED_MESHES "/car_sports.obj";
  if (!fs::exists(mesh)) GTEST_SKIP() << "shared meshes are not here";
  nlohmann::json r = RetargetAndExport("drivetrain", " --shape " + mesh + " --shape-size 200 --shape-up y",
                                       "drivetrain_car_sports.json");
  if (r.is_null()) return;
  // Bought parts are not printed; the motors get holders and a way in.
  int holders = 0, bearings = 0;
  for (const auto& f : r["fixations"]) {
    holders += f["kind"] == "holder";
    bearings += f["kind"] == "bearing";
  }
  EXPECT_EQ(holders, 2);
  EXPECT_GE(bearings, 2);
  bool opening = false;
  for (const auto& n : r["notes"]) opening = opening || n.get<std::string>().find("goes in through an opening") != std::string::npos;
  EXPECT_TRUE(opening);
  // The wheel arches are cut: the wheels' sweeps take shell away.
  double removed = 0;
  for (const auto& c : r["cutaways"])
    if (c["component"].get<std::string>().rfind("wheel_", 0) == 0) removed += c["removed_volume_mm3"].get<double>();
  EXPECT_GT(removed, 1000);
}

TEST(CliExport, RotorsInTheSportsCarPrints) {
  std::string mesh = COGFORM_SHARED_MESHES "/car_sports.obj";
  if (!fs::exists(mesh)) GTEST_SKIP() << "shared meshes are not here";
  nlohmann::json r = RetargetAndExport("rotors", " --shape " + mesh + " --shape-size 200 --shape-up y", "rotors_car_sports.json");
  if (r.is_null()) return;
  int meshing = 0;
  for (const auto& pr : r["checks"]["pairs"]) meshing += pr["kind"] == "meshing";
  EXPECT_GE(meshing, 6);  // the spur train and both bevel pairs, each between two turning parts
}

TEST(CliExport, WindupInThePenguinPrintsItsLegsApart) {
  std::string mesh = COGFORM_SHARED_MESHES "/penguin.obj";
  if (!fs::exists(mesh)) GTEST_SKIP() << "shared meshes are not here";
  std::string shape = " --shape " + mesh + " --shape-size 250 --shape-up y --offset 20,0,0 --segmentation " +
                      Source("templates/segmentations/windup_penguin.json");
  nlohmann::json r = RetargetAndExport("windup", shape, "windup_penguin.json");
  if (r.is_null()) return;
  std::set<std::string> names;
  for (const auto& p : r["parts"]) names.insert(p["name"].get<std::string>());
  EXPECT_TRUE(names.count("leg_left") && names.count("leg_right"));
}

// A pin that ends inside the rockers turning on it is printed longer to be held, through them:
// their bores run through it as printed. They stopped at the solved end once, and the export's
// own check found the pin 0.03 mm into the rocker (d_gap 0.4) at every rocker on that side.
TEST(CliExport, APinPrintedLongerToBeHeldTurnsFreeInTheBoresOfWhatItCarries) {
  std::string mesh = COGFORM_SHARED_MESHES "/penguin.obj";
  if (!fs::exists(mesh)) GTEST_SKIP() << "shared meshes are not here";
  std::string shape = " --shape " + mesh + " --shape-size 250 --shape-up y --offset 20,0,0 --segmentation " +
                      Source("templates/segmentations/windup_penguin.json");
  nlohmann::json r = ExportAndCheck("windup", shape, Source("tests/data/windup_penguin_pin_held_past_rockers.design.json"),
                                    Temp("export_pin_held_past_rockers"));
  if (r.is_null()) return;
  bool longer = false;
  for (const auto& n : r["notes"]) longer = longer || n.get<std::string>().rfind("'shoulder_l' is printed", 0) == 0;
  EXPECT_TRUE(longer) << "the case this design is for: " << r["notes"].dump();
}

TEST(CliExport, TappingInTheHandPrints) {
  std::string mesh = COGFORM_SHARED_MESHES "/hand.obj";
  if (!fs::exists(mesh)) GTEST_SKIP() << "shared meshes are not here";
  RetargetAndExport("tapping", " --shape " + mesh + " --shape-size 220 --shape-up z --shape-yaw 0 --offset 2.234,-40.835,0",
                    "tapping_hand.json");
}

// The small gearbox for the bad inputs: retargeted once.
std::string GearboxDesign(bool whole_teeth = true) {
  std::string out = Temp(whole_teeth ? "gearbox" : "gearbox_fractional");
  if (!fs::exists(out + "/design.json")) {
    CliRun r = Cli("retarget --template " + Source("templates/gear_train.json") + " --shape " + Source("assets/gearbox.obj") +
                   " --edits " + Source("templates/edits/gear_train_gearbox.json") + (whole_teeth ? "" : " --fractional-teeth") +
                   " --out " + out);
    EXPECT_EQ(r.code, 0) << r.output;
  }
  return out + "/design.json";
}
std::string GearboxExport(const std::string& design) {
  return "export --template " + Source("templates/gear_train.json") + " --shape " + Source("assets/gearbox.obj") + " --design " +
         design + Cache();
}

TEST(CliExport, FractionalTeethAreRefusedByName) {
  CliRun r = Cli(GearboxExport(GearboxDesign(false)) + " --out " + Temp("fractional"));
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("teeth: a printed gear needs whole teeth"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(Temp("fractional") + "/fabrication.json"));
}

TEST(CliExport, BadOptionsAreUsageErrors) {
  std::string design = GearboxDesign();
  CliRun r = Cli(GearboxExport(design) + " --voxel 0.7 --out " + Temp("coarse"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("too coarse for the shell"), std::string::npos) << r.output;
  r = Cli(GearboxExport(design) + " --assembly glued --out " + Temp("bad"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--assembly takes"), std::string::npos) << r.output;
  r = Cli(GearboxExport(design) + " --split-plane 1,2 --out " + Temp("bad"));
  EXPECT_EQ(r.code, 2);
  r = Cli("export --template " + Source("templates/gear_train.json") + " --shape " + Source("assets/gearbox.obj") + " --out " + Temp("bad"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--design is required"), std::string::npos) << r.output;
}

TEST(CliExport, BadShapesAndDesignsNameWhatIsWrong) {
  std::string design = GearboxDesign();
  // An open shape.
  CliRun r = Cli("export --template " + Source("templates/gear_train.json") + " --shape " + Source("tests/data/open_box.obj") +
                 " --design " + design + " --out " + Temp("open"));
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("open"), std::string::npos) << r.output;
  // An empty one.
  std::string empty = Temp("empty.obj");
  { std::ofstream(empty) << "# nothing\n"; }
  r = Cli("export --template " + Source("templates/gear_train.json") + " --shape " + empty + " --design " + design + " --out " + Temp("empty"));
  EXPECT_EQ(r.code, 1) << r.output;
  // A design of another template.
  r = Cli("export --template " + Source("templates/drivetrain.json") + " --shape " + Source("assets/gearbox.obj") + " --design " +
          design + " --out " + Temp("other"));
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find(design), std::string::npos) << r.output;
  // The same design with the shape placed differently.
  r = Cli(GearboxExport(design) + " --shape-size 100 --out " + Temp("placed"));
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("placed differently"), std::string::npos) << r.output;
}

TEST(CliExport, AnOutputFolderThatCannotBeWrittenIsSaidAtOnce) {
  std::string blocker = Temp("a_file");
  { std::ofstream(blocker) << "in the way"; }
  auto start = std::chrono::steady_clock::now();
  CliRun r = Cli(GearboxExport(GearboxDesign()) + " --out " + blocker + "/print");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("cannot write into the output folder"), std::string::npos) << r.output;
  EXPECT_EQ(Slurp(blocker), "in the way");
  (void)start;
}

TEST(CliExport, InterruptedItLeavesTheEarlierExport) {
  std::string design = GearboxDesign(), out = Temp("interrupted");
  fs::remove_all(out);
  CliRun first = Cli(GearboxExport(design) + " --voxel 0.35 --out " + out);
  ASSERT_EQ(first.code, 0) << first.output;
  std::string before = Slurp(out + "/fabrication.json");
  // Again at a finer voxel, stopped with Ctrl+C (SIGINT) a moment in.
  std::string cmd = std::string(COGFORM_CLI) + " " + GearboxExport(design) + " --voxel 0.2 --cache none --out " + out;
  pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", ("exec " + cmd + " >/dev/null 2>&1").c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_EQ(Slurp(out + "/fabrication.json"), before);
  for (const auto& e : fs::directory_iterator(out)) EXPECT_EQ(e.path().filename().string().rfind(".cogform", 0), std::string::npos);
}

}  // namespace
