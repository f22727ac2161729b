// End-to-end: the cogform CLI on real files, checked through its exit code and design.json.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "e2e/cli_run.h"
#include "support/scratch.h"

namespace {

std::string Source(const std::string& p) { return std::string(COGFORM_SOURCE_DIR) + "/" + p; }
std::string Temp(const std::string& p) { return cogform::testing::ScratchPath("e2e_" + p); }

using cogform_e2e::Cli;
using cogform_e2e::CliRun;

nlohmann::json ReadDesign(const std::string& dir) {
  std::ifstream in(dir + "/design.json");
  return nlohmann::json::parse(in);
}

void ExpectValidDrivetrain(const nlohmann::json& d) {
  const auto& s = d["summary"];
  EXPECT_LE(s["max_hard_residual"].get<double>(), 1e-6);
  EXPECT_TRUE(s["containment_ok"].get<bool>());
  EXPECT_GE(s["min_containment_margin"].get<double>(), 0);
  double rl = s["wheel_speeds_mm_per_driver_rad"]["wheel_rl"].get<double>();
  double rr = s["wheel_speeds_mm_per_driver_rad"]["wheel_rr"].get<double>();
  EXPECT_NEAR(rl, rr, 1e-6);
  int on_ground = 0;
  for (const auto& c : d["constraints"]) {
    if (c["functor"] == "wheel_on_ground") {
      EXPECT_LE(c["residual"].get<double>(), 1e-6) << c["name"];
      ++on_ground;
    }
  }
  EXPECT_EQ(on_ground, 4);
  EXPECT_GE(s["drag_steps"]["count"].get<int>(), 20);
}

TEST(Cli, RetargetsDrivetrainIntoTheProjectsCar) {
  std::string out = Temp("car");
  CliRun r = Cli("retarget --template " + Source("templates/drivetrain.json") + " --shape " + Source("assets/car.obj") +
              " --edits " + Source("templates/edits/drivetrain_car.json") + " --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("containment ok by Embree"), std::string::npos) << r.output;
  ExpectValidDrivetrain(ReadDesign(out));
}

TEST(Cli, RetargetsDrivetrainIntoTheSportsCar) {
  std::string mesh = COGFORM_SHARED_MESHES "/car_sports.obj";
  if (!std::filesystem::exists(mesh)) GTEST_SKIP() << "shared meshes are not here";
  std::string out = Temp("car_sports");
  CliRun r = Cli("retarget --template " + Source("templates/drivetrain.json") + " --shape " + mesh +
              " --shape-size 200 --shape-up y --edits " + Source("templates/edits/drivetrain_car_sports.json") +
              " --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  nlohmann::json d = ReadDesign(out);
  ExpectValidDrivetrain(d);
  // The rear wheels ended at the rear wheel arches (x = 64, y = +-38.7) within a few mm.
  for (const auto& c : d["components"])
    if (c["id"] == "wheel_rr") {
      EXPECT_NEAR(c["position"][0].get<double>(), 64, 3);
      EXPECT_NEAR(c["position"][1].get<double>(), 38.7, 1.5);
    }
}

// Zero drags: retarget places the template by itself (the automatic fit), and what it accepts
// passes simulate, outside parts outside and teeth whole.
void ExpectZeroDragFit(const std::string& name, const std::string& mesh, const std::string& shape_options) {
  std::string out = Temp("fit_" + name);
  std::string common = " --template " + Source("templates/" + name + ".json") + " --shape " + mesh + shape_options;
  // No time budget: the same fit however loaded the machine is.
  CliRun r = Cli("retarget" + common + " --fit-seconds inf --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("placements screened"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("fitted at"), std::string::npos) << r.output;
  nlohmann::json d = ReadDesign(out);
  EXPECT_TRUE(d["summary"]["containment_ok"].get<bool>());
  if (d["summary"].contains("outside")) EXPECT_TRUE(d["summary"]["outside"]["ok"].get<bool>());
  // The summary line of the parts kept outside, printed only for a template that has them.
  EXPECT_EQ(r.output.find("outside parts clear by Embree") != std::string::npos, d["summary"].contains("outside")) << r.output;
  for (const auto& c : d["components"])
    if (c["parameters"].contains("teeth"))
      EXPECT_NEAR(c["parameters"]["teeth"].get<double>(), std::round(c["parameters"]["teeth"].get<double>()), 1e-9) << c["id"];
  CliRun sim = Cli("simulate" + common + " --design " + out + "/design.json --out " + out);
  EXPECT_EQ(sim.code, 0) << sim.output;
}

TEST(Cli, WithNoDragsTheFitPlacesRotorsInThePickup) {
  ExpectZeroDragFit("rotors", Source("assets/pickup.obj"), "");
}

TEST(Cli, WithNoDragsTheFitLiftsTheDrivetrainIntoTheCow) {
  std::string mesh = COGFORM_SHARED_MESHES "/spot_cow.obj";
  if (!std::filesystem::exists(mesh)) GTEST_SKIP() << "shared meshes are not here";
  ExpectZeroDragFit("drivetrain", mesh, " --shape-size 200 --shape-up y");
}

TEST(Cli, ContinuesFromItsOwnDesignAndRefusesAnotherPlacement) {
  std::string first = Temp("gear_first"), second = Temp("gear_second");
  std::string base = "retarget --template " + Source("templates/gear_train.json") + " --shape " + Source("assets/gearbox.obj");
  CliRun a = Cli(base + " --edits " + Source("templates/edits/gear_train_gearbox.json") + " --out " + first);
  ASSERT_EQ(a.code, 0) << a.output;
  CliRun b = Cli(base + " --design " + first + "/design.json --out " + second);
  ASSERT_EQ(b.code, 0) << b.output;
  nlohmann::json d1 = ReadDesign(first), d2 = ReadDesign(second);
  EXPECT_EQ(d2["user_constraints"].size(), d1["user_constraints"].size());
  for (size_t i = 0; i < d1["components"].size(); ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(d2["components"][i]["position"][k].get<double>(), d1["components"][i]["position"][k].get<double>(), 0.05);
  CliRun c = Cli(base + " --shape-size 100 --design " + first + "/design.json --out " + second);
  EXPECT_EQ(c.code, 1);
  EXPECT_NE(c.output.find("placed differently"), std::string::npos) << c.output;
  // An automatic up axis continues with the axis the design was made with.
  CliRun d = Cli(base + " --shape-up auto --design " + first + "/design.json --out " + second);
  EXPECT_EQ(d.code, 0) << d.output;
  EXPECT_NE(d.output.find("shape: the file's z axis is put up, as in"), std::string::npos) << d.output;
}

// The second run of a shape reads its distance field from the cache folder instead of building it,
// and ends exactly where the first did; --cache none keeps nothing.
TEST(Cli, TheShapesDistanceFieldIsKeptInTheCacheAndGivesTheSameDesign) {
  namespace fs = std::filesystem;
  std::string cache = Temp("sdf_cache"), first = Temp("cached_first"), second = Temp("cached_second"), bare = Temp("uncached");
  std::string base = "retarget --template " + Source("templates/gear_train.json") + " --shape " + Source("assets/gearbox.obj") +
                     " --edits " + Source("templates/edits/gear_train_gearbox.json");
  CliRun a = Cli(base + " --cache " + cache + " --out " + first);
  ASSERT_EQ(a.code, 0) << a.output;
  int fields = 0;
  for (const auto& e : fs::directory_iterator(cache)) fields += e.path().extension() == ".bin";
  EXPECT_EQ(fields, 1) << "one distance field for one shape";
  CliRun b = Cli(base + " --cache " + cache + " --out " + second);
  ASSERT_EQ(b.code, 0) << b.output;
  nlohmann::json d1 = ReadDesign(first), d2 = ReadDesign(second);
  ASSERT_EQ(d1["components"].size(), d2["components"].size());
  for (size_t i = 0; i < d1["components"].size(); ++i)
    EXPECT_EQ(d1["components"][i]["position"], d2["components"][i]["position"]) << d1["components"][i]["id"];
  EXPECT_EQ(d1["summary"]["min_containment_margin"], d2["summary"]["min_containment_margin"]);
  std::string none = Temp("sdf_cache_none");
  const char* old = std::getenv("XDG_CACHE_HOME");
  std::string kept = old ? old : "";
  setenv("XDG_CACHE_HOME", none.c_str(), 1);  // where the default cache would go
  CliRun c = Cli(base + " --cache none --out " + bare);
  if (old) setenv("XDG_CACHE_HOME", kept.c_str(), 1);
  else unsetenv("XDG_CACHE_HOME");
  ASSERT_EQ(c.code, 0) << c.output;
  EXPECT_FALSE(fs::exists(none)) << "--cache none writes no cache";
}

// The catalogue a template author reads: both tables, as FORMAT.md has them, and bad usage refused.
TEST(Cli, CataloguePrintsTheKindsAndConnectionsOfFormatMd) {
  CliRun r = Cli("catalogue");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("## component types"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("| `driving_disk` | `radius`, `thickness`, `crank_radius`, `phase`"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("| TOUCH | `spur_gear` | `spur_gear` | none |"), std::string::npos) << r.output;
  std::ifstream in(Source("templates/FORMAT.md"));
  std::string format((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string connections = r.output.substr(r.output.find("| type | a | b |"));
  EXPECT_NE(format.find(connections), std::string::npos) << "FORMAT.md's connection table is not what the CLI prints";
  CliRun bad = Cli("catalogue --json");
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("catalogue takes no options, not '--json'"), std::string::npos) << bad.output;
}

TEST(Cli, ProfileComparesBothMethodsOnTheSameSteps) {
  std::string json = Temp("profile.json");
  CliRun r = Cli("profile --template " + Source("templates/gear_train.json") + " --shape " + Source("assets/gearbox.obj") +
              " --edits " + Source("templates/edits/gear_train_gearbox.json") + " --method both --json " + json);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("median drag step ratio paper / fast"), std::string::npos) << r.output;
  std::ifstream in(json);
  nlohmann::json p = nlohmann::json::parse(in);
  EXPECT_GT(p["fast"]["drag_steps"]["count"].get<int>(), 0);
  EXPECT_LE(p["fast"]["max_hard_residual"].get<double>(), 1e-6);
  EXPECT_TRUE(p.contains("median_ratio_paper_over_fast"));
  // The Newton limit the suite divides by: measured, finite, and the fast step's multiple of it.
  ASSERT_TRUE(p.contains("newton_limit_ms")) << p.dump();
  EXPECT_GT(p["newton_limit_ms"].get<double>(), 0);
  EXPECT_NEAR(p["median_step_over_newton_limit"].get<double>(),
              p["fast"]["drag_steps"]["median_ms"].get<double>() / p["newton_limit_ms"].get<double>(), 1e-9);
}

// The same script's fast drag steps from continued starts (the default) and, with
// --no-continue-drags, from where each last step ended: both valid, the first cheaper.
TEST(Cli, ProfileWithContinuedDragsTakesFewerIterationsOnTheSameSteps) {
  int iterations[2] = {0, 0};
  for (int continued = 0; continued < 2; ++continued) {
    std::string json = Temp(continued ? "profile_continued.json" : "profile_plain.json");
    CliRun r = Cli("profile --template " + Source("templates/gear_train.json") + " --shape " + Source("assets/gearbox.obj") +
                   " --edits " + Source("templates/edits/gear_train_gearbox.json") + (continued ? "" : " --no-continue-drags") +
                   " --json " + json);
    ASSERT_EQ(r.code, 0) << r.output;
    std::ifstream in(json);
    nlohmann::json p = nlohmann::json::parse(in);
    EXPECT_LE(p["fast"]["max_hard_residual"].get<double>(), 1e-6);
    EXPECT_TRUE(p["fast"]["containment_ok"].get<bool>());
    EXPECT_EQ(p["fast"]["drag_steps"]["rejected"].get<int>(), 0);
    iterations[continued] = p["fast"]["drag_steps"]["iterations"].get<int>();
  }
  EXPECT_LT(iterations[1], iterations[0]) << "continued against plain starts";
}

// Each kind of broken input: a non-zero exit code and one line that says what and where.
class CliBadInput : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::ofstream(Temp("broken.json")) << "{\n  \"components\": [\n    {\"id\": \"a\" \"type\": \"axle\"}\n  ]\n}\n";
    std::ofstream(Temp("empty.obj")) << "# no faces\n";
    std::ofstream(Temp("short.stl"), std::ios::binary) << std::string(80, ' ') << std::string("\x0c\x00\x00\x00", 4)
                                                        << std::string(100, '\0');
  }
  CliRun Retarget(const std::string& tmpl, const std::string& shape, const std::string& extra = "") {
    return Cli("retarget --template " + tmpl + " --shape " + shape + " --out " + Temp("bad_out") + " " + extra);
  }
};

TEST_F(CliBadInput, BrokenTemplateJson) {
  CliRun r = Retarget(Temp("broken.json"), Source("assets/gearbox.obj"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("broken.json:3:"), std::string::npos) << r.output;
}

TEST_F(CliBadInput, OpenEmptyAndTruncatedMeshes) {
  CliRun open = Retarget(Source("templates/gear_train.json"), Source("tests/data/open_box.obj"));
  EXPECT_EQ(open.code, 1);
  EXPECT_NE(open.output.find("the mesh is open"), std::string::npos) << open.output;
  CliRun empty = Retarget(Source("templates/gear_train.json"), Temp("empty.obj"));
  EXPECT_EQ(empty.code, 1);
  EXPECT_NE(empty.output.find("no triangles"), std::string::npos) << empty.output;
  CliRun cut = Retarget(Source("templates/gear_train.json"), Temp("short.stl"));
  EXPECT_EQ(cut.code, 1);
  EXPECT_NE(cut.output.find("cut short"), std::string::npos) << cut.output;
}

// A set the solver refuses (teeth below the bounds, a parameter the template fixes) is an error
// naming the script, the edit and why, and nothing is written over the earlier result.
TEST_F(CliBadInput, ARefusedSetIsAnErrorAndWritesNothing) {
  std::string out = Temp("refused_set");
  std::filesystem::remove_all(out);
  for (const auto& [edit, why] : {std::pair{R"({"component": "gear_mid", "param": "teeth", "value": 3})", "outside its bounds"},
                                  std::pair{R"({"component": "motor", "param": "radius", "value": 7})", "fixed by the template"}}) {
    std::string script = Temp("refused_set.json");
    std::ofstream(script) << "{\"edits\": [{\"set\": " << edit << "}]}\n";
    CliRun r = Cli("retarget --template " + Source("templates/gear_train.json") + " --shape " + Source("assets/gearbox.obj") +
                   " --edits " + script + " --out " + out);
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_NE(r.output.find("refused_set.json: edits[0]: "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(why), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out + "/design.json"));
  }
}

// A set that cannot be met says which holds and declarations it conflicts with (issue 13 item 7).
TEST_F(CliBadInput, ARefusedSetSaysWhatItConflictsWith) {
  std::string script = Temp("conflicting_set.json");
  std::ofstream(script) << R"({"edits": [
    {"set": {"component": "gear_a", "param": "teeth", "value": 20, "fix": true}},
    {"set": {"component": "gear_rear", "param": "teeth", "value": 18, "fix": true}},
    {"set": {"component": "wheel_rr", "param": "radius", "value": 20}}]})";
  CliRun r = Cli("retarget --template " + Source("templates/drivetrain.json") + " --shape " + Source("assets/car.obj") +
                 " --edits " + script + " --out " + Temp("conflicting_set"));
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("edits[2]: wheel_rr.radius cannot be set to 20"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("cannot all hold: remove one"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("equal linear speed of wheel_rl and wheel_rr (functional[4])"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("gear_a's teeth held at 20"), std::string::npos) << r.output;
}

TEST_F(CliBadInput, UsageErrors) {
  EXPECT_EQ(Cli("retarget --template x").code, 2);
  EXPECT_EQ(Cli("retarget --frobnicate 1").code, 2);
  EXPECT_EQ(Cli("launch").code, 2);
  CliRun up = Retarget(Source("templates/gear_train.json"), Source("assets/gearbox.obj"), "--shape-up w");
  EXPECT_EQ(up.code, 2);
  EXPECT_NE(up.output.find("--shape-up takes x, y, z or auto"), std::string::npos);
}

// Files and folders are checked before any work: a folder given as a file, a file that is not
// there, an empty or blocked --out each say so in one line, exit 1, and nothing is solved first.
TEST_F(CliBadInput, FilesAndFoldersAreCheckedBeforeTheWork) {
  const std::string folder = Temp("a_folder"), blocker = Temp("in_the_way.txt");
  std::filesystem::create_directories(folder);
  { std::ofstream(blocker) << "in the way"; }
  const std::string gear_train = Source("templates/gear_train.json"), gearbox = Source("assets/gearbox.obj");
  struct Case {
    std::string args, says;
  } cases[] = {
      {"--template " + folder + " --shape " + gearbox + " --out " + Temp("bad_out"), folder + ": is a folder, not"},
      {"--template " + gear_train + " --shape " + folder + " --out " + Temp("bad_out"), folder + ": is a folder, not"},
      {"--template " + gear_train + " --shape " + Temp("no_such.obj") + " --out " + Temp("bad_out"), "no_such.obj: no such file"},
      // A device would be read without end (the run hung on /dev/zero).
      {"--template /dev/zero --shape " + gearbox + " --out " + Temp("bad_out"), "/dev/zero: is a device, not"},
      {"--template " + gear_train + " --shape " + gearbox + " --out ''", "--out needs a folder name"},
      {"--template " + gear_train + " --shape " + gearbox + " --out " + blocker, "names a file, not a folder"},
      {"--template " + gear_train + " --shape " + gearbox + " --out " + blocker + "/sub", "cannot write into the output folder"},
  };
  for (const auto& c : cases)
    for (const char* command : {"retarget ", "simulate "}) {
      CliRun r = Cli(command + c.args);
      EXPECT_EQ(r.code, 1) << command << c.args << ": " << r.output;
      EXPECT_NE(r.output.find(c.says), std::string::npos) << command << c.args << ": " << r.output;
      EXPECT_EQ(r.output.find("fit:"), std::string::npos) << "checked before the fit: " << r.output;
    }
  std::ifstream in(blocker);
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()), "in the way");
}

TEST_F(CliBadInput, HelpAfterACommandPrintsTheUsage) {
  for (const char* command : {"retarget --help", "export -h", "simulate --template x --help"}) {
    CliRun r = Cli(command);
    EXPECT_EQ(r.code, 0) << command << ": " << r.output;
    EXPECT_NE(r.output.find("cogform export   --template T"), std::string::npos) << command << ": " << r.output;
  }
}

TEST_F(CliBadInput, AValueOfTheWrongTypeIsAnErrorWithItsPath) {
  std::ifstream in(Source("templates/gear_train.json"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  size_t at = text.find("\"name\"");
  ASSERT_NE(at, std::string::npos);
  size_t value = text.find(':', at) + 1, end = text.find_first_of(",\n}", value);
  std::ofstream(Temp("typed.json")) << text.substr(0, value) << " 5" << text.substr(end);
  CliRun r = Retarget(Temp("typed.json"), Source("assets/gearbox.obj"));
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find(Temp("typed.json") + ": name: expected a string, got 5"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("terminate called"), std::string::npos) << r.output;
  std::ofstream(Temp("typed_edits.json")) << R"({"edits": [{"set": 5}]})";
  CliRun e = Retarget(Source("templates/gear_train.json"), Source("assets/gearbox.obj"), "--edits " + Temp("typed_edits.json"));
  EXPECT_EQ(e.code, 1) << e.output;
  EXPECT_NE(e.output.find(Temp("typed_edits.json") + ": edits[0].set: expected {"), std::string::npos) << e.output;
  EXPECT_EQ(e.output.find("terminate called"), std::string::npos) << e.output;
}

TEST_F(CliBadInput, UnknownComponentInTheEditScript) {
  std::ofstream(Temp("edits.json")) << R"({"edits": [{"drag": "flywheel", "to": [0, 0, 0]}]})";
  CliRun r = Retarget(Source("templates/gear_train.json"), Source("assets/gearbox.obj"), "--edits " + Temp("edits.json"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("edits[0].drag: the template has no component 'flywheel'"), std::string::npos) << r.output;
}

}  // namespace

namespace {

// Forward simulation of a retargeted design: the whole cycle of each driver, collision-free with
// the d_gap clearance, and the periodic trajectories closed.
TEST(CliSimulate, RetargetedCarMovesWithoutCollisions) {
  std::string out = Temp("simulate_car");
  CliRun r = Cli("retarget --template " + Source("templates/drivetrain.json") + " --shape " + Source("assets/car.obj") +
                 " --edits " + Source("templates/edits/drivetrain_car.json") + " --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  r = Cli("simulate --template " + Source("templates/drivetrain.json") + " --shape " + Source("assets/car.obj") +
          " --design " + out + "/design.json --samples 180 --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(out + "/simulation.json");
  nlohmann::json sim = nlohmann::json::parse(in);
  EXPECT_TRUE(sim["collision_free"].get<bool>());
  EXPECT_GE(sim["worst_clearance"].get<double>(), sim["d_gap"].get<double>());
  EXPECT_GE(sim["sample"].get<int>(), 0);
  ASSERT_EQ(sim["runs"].size(), 2u);
  for (const auto& run : sim["runs"]) {
    EXPECT_EQ(run["samples"].get<int>(), 181) << run["driver"];
    EXPECT_TRUE(run["motion_check"]["collision_free"].get<bool>()) << run["driver"];
    if (run["role"] == "steer") {
      EXPECT_GE(run["motion_check"]["worst_containment_margin"].get<double>(), 0);
      EXPECT_NEAR(run["input_max_rad"].get<double>(), 25 * M_PI / 180, 1e-12);
    }
    for (const auto& t : run["trajectories"]) {
      EXPECT_EQ(t["points"].size(), 181u);
      // Steering sweeps back to the start, and the slowest wheel's rim closes its revolution.
      bool periodic = run["role"] == "steer" || t["component"] == "wheel_rl" || t["component"] == "wheel_rr";
      if (periodic) EXPECT_TRUE(t["closed"].get<bool>()) << run["driver"] << " " << t["component"];
    }
  }
}

TEST(CliSimulate, BadOptionsAreUsageErrors) {
  CliRun r = Cli("simulate --template " + Source("templates/drivetrain.json") + " --shape " + Source("assets/car.obj") +
                 " --samples 3 --out " + Temp("simulate_bad"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--samples"), std::string::npos) << r.output;
  r = Cli("simulate --template " + Source("templates/drivetrain.json") + " --shape " + Source("assets/car.obj"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--out is required"), std::string::npos) << r.output;
}

}  // namespace

namespace {

// One template end to end: retarget into a shape with an edit script (at least 10 drag steps,
// every hard constraint met, containment ok by Embree, the component count printed), then one
// cycle of forward simulation without a lock-up or a collision. Fills design and sim.
void RetargetAndSimulate(const std::string& name, const std::string& shape, const std::string& edits, int components,
                         nlohmann::json* design, nlohmann::json* sim) {
  std::string out = Temp(name);
  CliRun r = Cli("retarget --template " + Source("templates/" + name + ".json") + shape + " --edits " +
                 Source("templates/edits/" + edits) + " --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find(std::to_string(components) + " components"), std::string::npos) << r.output;
  *design = ReadDesign(out);
  EXPECT_LE((*design)["summary"]["max_hard_residual"].get<double>(), 1e-6);
  EXPECT_TRUE((*design)["summary"]["containment_ok"].get<bool>());
  EXPECT_GE((*design)["summary"]["drag_steps"]["count"].get<int>(), 10);

  r = Cli("simulate --template " + Source("templates/" + name + ".json") + shape + " --design " + out +
          "/design.json --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(out + "/simulation.json");
  *sim = nlohmann::json::parse(in);
  EXPECT_TRUE((*sim)["collision_free"].get<bool>());
  EXPECT_GE((*sim)["worst_clearance"].get<double>(), (*sim)["d_gap"].get<double>());
  for (const auto& run : (*sim)["runs"]) EXPECT_TRUE(run["lockups"].empty()) << run["driver"];
}

// ROTORS end to end: retargeted into the sports car with the wheels dragged to the arches, then
// pushed through a wheel revolution: collision-free, both propellers back where they started, and
// every rim too (the free front wheels are kept as large as the driven rear ones).
TEST(CliRotors, RetargetsIntoTheSportsCarAndTurnsThePropellers) {
  std::string mesh = COGFORM_SHARED_MESHES "/car_sports.obj";
  if (!std::filesystem::exists(mesh)) GTEST_SKIP() << "shared meshes are not here";
  nlohmann::json d, sim;
  RetargetAndSimulate("rotors", " --shape " + mesh + " --shape-size 200 --shape-up y", "rotors_car_sports.json", 26, &d, &sim);
  if (HasFatalFailure()) return;
  EXPECT_EQ(d["summary"]["counts"]["containment_components"].get<int>(), 15);
  for (const auto& c : d["components"])
    if (c["id"] == "wheel_rr") EXPECT_NEAR(c["position"][0].get<double>(), 64, 3);
  EXPECT_EQ(d["summary"]["counts"]["functional_specs"].get<int>(), 7);
  int tips = 0, rims = 0;
  for (const auto& t : sim["runs"][0]["trajectories"]) {
    tips += t["point"] == "tip";
    rims += t["point"] == "rim";
    EXPECT_TRUE(t["closed"].get<bool>()) << t["component"] << " " << t["point"];
  }
  EXPECT_EQ(tips, 2);
  EXPECT_EQ(rims, 15);  // 4 wheels, 11 gears
}

// WIND-UP in the penguin, placed 20 mm forward over its feet: the four feet pulled down into the
// feet, which are segmented off as the legs; then one crank turn. Each side's slider-crank
// stamps its leg by twice the crank radius and its four-bar swings the arm; every link end comes
// back to where it started, and each leg rides rigidly on its two foot handles.
TEST(CliWindup, RetargetsIntoThePenguinAndWalksAFullCrankTurn) {
  std::string mesh = COGFORM_SHARED_MESHES "/penguin.obj";
  if (!std::filesystem::exists(mesh)) GTEST_SKIP() << "shared meshes are not here";
  nlohmann::json d, sim;
  RetargetAndSimulate("windup",
                      " --shape " + mesh + " --shape-size 250 --shape-up y --offset 20,0,0 --segmentation " +
                          Source("templates/segmentations/windup_penguin.json"),
                      "windup_penguin.json", 44, &d, &sim);
  if (HasFatalFailure()) return;
  EXPECT_TRUE(d["summary"]["part_containment"]["ok"].get<bool>()) << d["summary"]["part_containment"]["message"];
  // The solver kept containment per part: each foot handle inside its leg (2 cuts each), each of
  // the 36 inside components out of both legs; all met.
  int part_terms = 0;
  for (const auto& c : d["constraints"])
    if (c["functor"] == "part_side") {
      ++part_terms;
      EXPECT_EQ(c["residual"].get<double>(), 0) << c["name"];
    }
  EXPECT_EQ(part_terms, 4 * 2 + 36 * 2);
  // The paper's counts (46 components, 67 mechanical, 0 functional, 36 containment): 60
  // connections and 10 hand handles held by the pins through their rocker ends; kept inside the
  // shape, the 36 inside components and the 4 foot handles, in their legs' solid. Our two
  // functional specs are the proportions the walker scales by (the paper's WIND-UP has a fixed size).
  EXPECT_EQ(d["summary"]["counts"]["connections"].get<int>(), 60);
  EXPECT_EQ(d["summary"]["counts"]["handles_on_pins"].get<int>(), 10);
  EXPECT_EQ(d["summary"]["counts"]["functional_specs"].get<int>(), 2);
  EXPECT_EQ(d["summary"]["counts"]["containment_components"].get<int>(), 40);
  for (const auto& c : d["components"])
    if (c["id"] == "foot_front_r") {  // pulled down to z = 15, then lifted about 2 mm with the crank
      EXPECT_GT(c["position"][2].get<double>(), 14);
      EXPECT_LT(c["position"][2].get<double>(), 19);
    }
  // The walker scales as one: its crank stays near the template's 6 mm. How near is the drags'
  // outcome, not the script's: 6.09 mm before the phase frame was defined from down, 5.57 mm since.
  double crank = 0;
  for (const auto& c : d["components"])
    if (c["id"] == "disk_l") crank = c["parameters"]["crank_radius"].get<double>();
  EXPECT_NEAR(crank, 6, 0.6);
  const auto& run = sim["runs"][0];
  for (const auto& t : run["trajectories"]) EXPECT_TRUE(t["closed"].get<bool>()) << t["component"];
  ASSERT_EQ(run["parts"].size(), 2u);
  for (const auto& part : run["parts"]) {
    EXPECT_LT(part["handle_spread_mm"].get<double>(), 1e-3) << part["part"];
    ASSERT_EQ(part["poses"].size(), run["samples"].get<size_t>());
    double lo = 1e9, hi = -1e9;
    for (const auto& p : part["poses"]) {
      EXPECT_NEAR(p[0].get<double>(), 1, 1e-9);  // a leg slides: no turn
      lo = std::min(lo, p[6].get<double>()), hi = std::max(hi, p[6].get<double>());
    }
    EXPECT_NEAR(hi - lo, 2 * crank, 0.1) << part["part"];  // the stroke: twice the crank
  }
  // profile replays the same script with the segmentation: the very same solver steps.
  std::string json = Temp("windup_profile.json");
  CliRun r = Cli("profile --template " + Source("templates/windup.json") + " --shape " + mesh +
                 " --shape-size 250 --shape-up y --offset 20,0,0 --segmentation " +
                 Source("templates/segmentations/windup_penguin.json") + " --edits " +
                 Source("templates/edits/windup_penguin.json") + " --method fast --json " + json);
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(json);
  nlohmann::json p = nlohmann::json::parse(in);
  EXPECT_EQ(p["fast"]["drag_steps"]["iterations"], d["summary"]["drag_steps"]["iterations"]);
  EXPECT_EQ(p["fast"]["drag_steps"]["count"], d["summary"]["drag_steps"]["count"]);
}

// TAPPING in the hand, lying palm down: the elliptic chain and the little finger nudged inside
// the palm, then one input turn. Five fingers tap (the thumb in the thenar); the elliptic stages
// make the strokes uneven, so at least one finger's tap takes under a tenth of the cycle.
TEST(CliTapping, RetargetsIntoTheHandAndTapsUnevenly) {
  std::string mesh = COGFORM_SHARED_MESHES "/hand.obj";
  if (!std::filesystem::exists(mesh)) GTEST_SKIP() << "shared meshes are not here";
  nlohmann::json d, sim;
  RetargetAndSimulate("tapping", " --shape " + mesh + " --shape-size 220 --shape-up z --shape-yaw 0 --offset 2.234,-40.835,0",
                      "tapping_hand.json", 48, &d, &sim);
  if (HasFatalFailure()) return;
  EXPECT_EQ(d["summary"]["counts"]["containment_components"].get<int>(), 48);  // the tips too
  // The paper's counts: 64 mechanical and no functional constraints (the pins' PARALLEL is
  // mechanical): 57 connections and the 5 tips held by their joint pins. Our one functional spec
  // is the proportion the mechanism scales by.
  EXPECT_EQ(d["summary"]["counts"]["connections"].get<int>(), 57);
  EXPECT_EQ(d["summary"]["counts"]["handles_on_pins"].get<int>(), 5);
  EXPECT_EQ(d["summary"]["counts"]["functional_specs"].get<int>(), 1);
  int tips = 0;
  double quickest = 1;
  for (const auto& t : sim["runs"][0]["trajectories"]) {
    EXPECT_TRUE(t["closed"].get<bool>()) << t["component"];
    if (t["component"].get<std::string>().rfind("tip_", 0) != 0) continue;
    ++tips;
    std::vector<double> z;
    for (const auto& p : t["points"]) z.push_back(p[2].get<double>());
    int n = static_cast<int>(z.size()) - 1;
    int hi = static_cast<int>(std::max_element(z.begin(), z.end()) - z.begin());
    int lo = static_cast<int>(std::min_element(z.begin(), z.end()) - z.begin());
    EXPECT_GT(z[hi] - z[lo], 1.0) << t["component"];  // the finger swings
    int down = ((lo - hi) % n + n) % n;
    quickest = std::min(quickest, std::min(down, n - down) / static_cast<double>(n));
  }
  EXPECT_EQ(tips, 5);
  EXPECT_LT(quickest, 0.1);
}

}  // namespace
