// End-to-end tests of cogform-gui: the real window under Xvfb (Mesa), driven by a replayed edit
// script and by real X input events (xdotool). Screenshots and reports stay in the artefact
// folder for people to look at.
#include <gtest/gtest.h>
#include <stb_image.h>

#include <Eigen/Core>
#include <cstdlib>
#include <set>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kGui = COGFORM_GUI;
const std::string kXvfb = "xvfb-run -a -s \"-screen 0 1280x1024x24\" ";

std::string ArtefactDir(const std::string& name) {
  fs::path dir = fs::path(COGFORM_ARTEFACTS) / name;
  fs::create_directories(dir);
  return dir.string();
}

bool HaveTool(const std::string& tool) { return std::system(("command -v " + tool + " > /dev/null").c_str()) == 0; }

int RunCommand(const std::string& command) {
  int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

json ReadJson(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  if (!in.good()) return json();
  return json::parse(in);
}

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  std::array<int, 3> at(int x, int y) const {
    size_t i = (static_cast<size_t>(y) * width + x) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
  // Mean colour of the 5 x 5 pixels around (x, y).
  std::array<double, 3> mean(double cx, double cy) const {
    std::array<double, 3> m{0, 0, 0};
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        auto p = at(static_cast<int>(cx) + dx, static_cast<int>(cy) + dy);
        for (int k = 0; k < 3; ++k) m[k] += p[k] / 25.0;
      }
    return m;
  }
};

Image ReadPng(const std::string& path) {
  Image img;
  int channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &img.width, &img.height, &channels, 3);
  EXPECT_NE(data, nullptr) << path;
  if (data) img.rgb.assign(data, data + static_cast<size_t>(img.width) * img.height * 3), stbi_image_free(data);
  return img;
}

// A screenshot that shows something: many distinct colours, not one flat fill.
void ExpectNotBlank(const Image& img, const std::string& what) {
  ASSERT_GT(img.width, 0) << what;
  std::set<int> colours;
  for (size_t i = 0; i + 2 < img.rgb.size(); i += 3 * 7) colours.insert(img.rgb[i] << 16 | img.rgb[i + 1] << 8 | img.rgb[i + 2]);
  EXPECT_GT(colours.size(), 200u) << what << " looks blank";
}

const json* Component(const json& report, const std::string& id) {
  for (const auto& c : report["components"])
    if (c["id"] == id) return &c;
  return nullptr;
}

class GuiTest : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* tool : {"xvfb-run", "xdotool", "jq"})
      ASSERT_TRUE(HaveTool(tool)) << tool << " is missing: tools/install-deps.sh --gui installs it";
  }
};

TEST_F(GuiTest, ScriptedDragOfAWheelEndsAtTheTargetInBlueUnderTheShape) {
  std::string dir = ArtefactDir("scripted_drag");
  // 100 drag steps of the right rear wheel towards its wheel arch, then release.
  const Eigen::Vector3d target(58, 37, 24.18);
  std::string script = dir + "/drag_wheel_rr.json";
  std::ofstream(script) << R"({"edits": [{"drag": "wheel_rr", "to": [[50, 35.5, 24.18], [58, 37, 24.18]], "steps": 100}]})";
  std::string common = kGui + " --script " + script + " --exit --size 1280x800";
  ASSERT_EQ(RunCommand(kXvfb + common + " --screenshot " + dir + "/final.png --report " + dir + "/report.json --artefacts " + dir +
                " > " + dir + "/gui.log 2>&1"),
            0)
      << "see " << dir << "/gui.log";
  json report = ReadJson(dir + "/report.json");
  ASSERT_TRUE(report.is_object());
  const json* wheel = Component(report, "wheel_rr");
  ASSERT_NE(wheel, nullptr);
  Eigen::Vector3d at((*wheel)["position"][0], (*wheel)["position"][1], (*wheel)["position"][2]);
  EXPECT_LT((at - target).norm(), 0.5) << "the wheel ended at " << at.transpose();
  EXPECT_LE(report["summary"]["max_hard_residual"].get<double>(), 1e-6);
  EXPECT_TRUE(report["summary"]["containment_ok"].get<bool>());
  ASSERT_EQ(report["user_constraints"].size(), 1u);
  EXPECT_EQ(report["user_constraints"][0]["component"], "wheel_rr");
  const json& gui = report["gui"];
  // The script waits for each step and the press solves nothing: the worker takes the steps the
  // CLI takes on this script, one per point of its path (cogform profile counts 101).
  EXPECT_EQ(gui["solver_drag_steps"].get<int>(), 101);
  std::printf("[ measure  ] 100-step scripted drag of DRIVETRAIN's wheel_rr under Xvfb: median frame interval %.2f ms, "
              "frame work %.2f ms over %d drag frames; median solver drag step %.2f ms (worker thread, %d steps)\n",
              gui["drag_frame_ms_median"].get<double>(), gui["drag_frame_work_ms_median"].get<double>(),
              gui["drag_frames"].get<int>(), gui["solver_drag_step_ms_median"].get<double>(),
              gui["solver_drag_steps"].get<int>());

  // The final frame: the wheel is blue (sticky user constraint) and the shape is drawn over it.
  Image final_png = ReadPng(dir + "/final.png");
  ExpectNotBlank(final_png, "final.png");
  ASSERT_TRUE(gui["component_pixels"].contains("wheel_rr"));
  double px = gui["component_pixels"]["wheel_rr"][0], py = gui["component_pixels"]["wheel_rr"][1];
  auto blue = final_png.mean(px, py);
  EXPECT_GT(blue[2], blue[0] + 20) << "not blue at the wheel";
  EXPECT_GT(blue[2], blue[1] + 15) << "not blue at the wheel";
  // The same frame without the shape: the wheel's pixels change, so the shape covers it, and it
  // stays blue, so the shape is see-through.
  ASSERT_EQ(RunCommand(kXvfb + common + " --shape-opacity 0 --screenshot " + dir + "/final_without_shape.png > /dev/null 2>&1"), 0);
  Image bare = ReadPng(dir + "/final_without_shape.png");
  auto plain = bare.mean(px, py);
  double diff = std::abs(plain[0] - blue[0]) + std::abs(plain[1] - blue[1]) + std::abs(plain[2] - blue[2]);
  EXPECT_GT(diff, 15) << "the shape does not show over the wheel";
  EXPECT_GT(plain[2], plain[0] + 40) << "not blue at the wheel without the shape";
  EXPECT_GT(plain[2] - plain[0], blue[2] - blue[0]) << "the grey shape over the wheel should wash its blue out";

  // The hover, drag and sticky states of the first drag are saved too.
  Image hover = ReadPng(dir + "/hover.png"), drag = ReadPng(dir + "/drag.png"), sticky = ReadPng(dir + "/sticky.png");
  ExpectNotBlank(hover, "hover.png");
  ExpectNotBlank(drag, "drag.png");
  ExpectNotBlank(sticky, "sticky.png");
}

TEST_F(GuiTest, RealMouseDragThenSaveUndoRedoAndReopenTheSession) {
  std::string dir = ArtefactDir("xdotool_drag");
  std::string driver = std::string(COGFORM_SOURCE_DIR) + "/tests/gui/drive_with_xdotool.sh";
  ASSERT_EQ(RunCommand(kXvfb + "bash " + driver + " " + kGui + " " + dir + " wheel_fl > " + dir + "/driver.log 2>&1"), 0)
      << "see " << dir << "/driver.log and gui.log";
  json start = ReadJson(dir + "/stage_start.json"), hover = ReadJson(dir + "/stage_hover.json"),
       dragged = ReadJson(dir + "/stage_dragged.json"), undone = ReadJson(dir + "/stage_undone.json"),
       redone = ReadJson(dir + "/stage_redone.json");
  EXPECT_EQ(hover["hovered"], "wheel_fl");
  auto position = [](const json& probe) {
    const json& p = probe["positions"]["wheel_fl"];
    return Eigen::Vector3d(p[0], p[1], p[2]);
  };
  double moved = (position(dragged) - position(start)).norm();
  EXPECT_GT(moved, 1.0) << "the mouse drag did not move the wheel";
  EXPECT_LE(dragged["max_hard_residual"].get<double>(), 1e-6);
  EXPECT_EQ(dragged["user_constraints"], json::array({"wheel_fl"}));
  // Undo gives back the opening state exactly, redo the dragged one.
  EXPECT_EQ(undone["positions"], start["positions"]);
  EXPECT_EQ(undone["user_constraints"], json::array());
  EXPECT_EQ(redone["positions"], dragged["positions"]);
  EXPECT_EQ(redone["user_constraints"], json::array({"wheel_fl"}));
  std::printf("[ measure  ] the mouse drag moved wheel_fl by %.2f mm\n", moved);

  // Quitting after edits saved them, without being asked.
  EXPECT_TRUE(fs::exists(dir + "/session.cogform.json.autosave.json"));
  // The session saved with Ctrl+S opens to the same design, bit for bit.
  json before = ReadJson(dir + "/report.json");
  ASSERT_TRUE(fs::exists(dir + "/session.cogform.json"));
  ASSERT_EQ(RunCommand(kXvfb + kGui + " --session " + dir + "/session.cogform.json --exit --report " + dir +
                "/reopened.json --screenshot " + dir + "/reopened.png > " + dir + "/reopen.log 2>&1"),
            0);
  json after = ReadJson(dir + "/reopened.json");
  EXPECT_EQ(after["components"], before["components"]);
  EXPECT_EQ(after["user_constraints"], before["user_constraints"]);
  EXPECT_EQ(after["fixed_parameters"], before["fixed_parameters"]);
  EXPECT_EQ(after["gui"]["camera"], before["gui"]["camera"]);  // the view is part of the session
}

TEST_F(GuiTest, TheEditorSimulatesTheRetargetedCarAndShowsItsTightestSample) {
  std::string dir = ArtefactDir("motion");
  ASSERT_EQ(RunCommand(kXvfb + kGui + " --script " + std::string(COGFORM_SOURCE_DIR) +
                       "/templates/edits/drivetrain_car.json --simulate --exit --size 1280x800 --screenshot " + dir +
                       "/worst_sample.png --report " + dir + "/report.json > " + dir + "/gui.log 2>&1"),
            0)
      << "see " << dir << "/gui.log";
  json report = ReadJson(dir + "/report.json");
  const json& sim = report["gui"]["simulation"];
  ASSERT_TRUE(sim.is_object()) << report["gui"].dump();
  EXPECT_TRUE(sim["collision_free"].get<bool>());
  EXPECT_GE(sim["worst_clearance"].get<double>(), sim["d_gap"].get<double>());
  ASSERT_EQ(sim["runs"].size(), 2u);
  for (const auto& run : sim["runs"]) EXPECT_TRUE(run["lockups"].empty()) << run["driver"];
  EXPECT_LE(report["summary"]["max_hard_residual"].get<double>(), 1e-6);
  ExpectNotBlank(ReadPng(dir + "/worst_sample.png"), "worst_sample.png");
}

// The editor exports the printable parts on its worker (the teeth made whole first, an edit undo
// takes back): the files are written and checked, and the cutaways show in the viewport in red
// and the fixations in green, which the same view before the export has none of.
TEST_F(GuiTest, TheEditorExportsTheCarAndShowsItsCutawaysAndFixations) {
  std::string dir = ArtefactDir("export");
  fs::remove_all(dir + "/print");
  std::string script = std::string(COGFORM_SOURCE_DIR) + "/templates/edits/drivetrain_car.json";
  ASSERT_EQ(RunCommand(kXvfb + kGui + " --script " + script + " --exit --size 1280x800 --screenshot " + dir + "/before.png > " +
                       dir + "/before.log 2>&1"),
            0);
  ASSERT_EQ(RunCommand(kXvfb + kGui + " --script " + script + " --export " + dir + "/print --exit --size 1280x800 --screenshot " +
                       dir + "/exported.png > " + dir + "/gui.log 2>&1"),
            0)
      << "see " << dir << "/gui.log";
  json report = ReadJson(dir + "/print/fabrication.json");
  ASSERT_TRUE(report.is_object());
  EXPECT_TRUE(report["checks"]["ok"].get<bool>()) << report["checks"]["failures"].dump();
  for (const auto& file : report["files"]) EXPECT_TRUE(fs::exists(dir + "/print/" + file.get<std::string>())) << file;
  auto marked = [](const Image& img) {
    int red = 0, green = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        auto p = img.at(x, y);
        red += p[0] > p[1] + 40 && p[0] > p[2] + 40;
        green += p[1] > p[0] + 50 && p[1] > p[2] + 40;
      }
    return std::pair<int, int>(red, green);
  };
  auto [red_before, green_before] = marked(ReadPng(dir + "/before.png"));
  auto [red, green] = marked(ReadPng(dir + "/exported.png"));
  EXPECT_GT(red, red_before + 2000) << "no cutaways drawn";
  EXPECT_GT(green, green_before + 300) << "no fixations drawn";
}

// The editor places a shape as the CLI does (--offset) and takes its segmentation: WIND-UP in the
// penguin with its two legs cut off, after the CLI's edit script every component inside its part.
TEST_F(GuiTest, OpensTheWindupInThePenguinWithItsLegsSegmented) {
  std::string mesh = COGFORM_SHARED_MESHES "/penguin.obj";
  if (!fs::exists(mesh)) GTEST_SKIP() << "shared meshes are not here";
  std::string dir = ArtefactDir("segmented");
  std::string src = COGFORM_SOURCE_DIR;
  ASSERT_EQ(RunCommand(kXvfb + kGui + " --template " + src + "/templates/windup.json --shape " + mesh +
                       " --shape-size 250 --shape-up y --offset 20,0,0 --segmentation " + src +
                       "/templates/segmentations/windup_penguin.json --script " + src +
                       "/templates/edits/windup_penguin.json --exit --screenshot " + dir +
                       "/penguin.png --report " + dir + "/report.json > " + dir + "/gui.log 2>&1"),
            0)
      << "see " << dir << "/gui.log";
  json report = ReadJson(dir + "/report.json");
  const json& parts = report["summary"]["part_containment"];
  ASSERT_TRUE(parts.is_object()) << report["summary"].dump();
  EXPECT_TRUE(parts["ok"].get<bool>()) << parts["message"];
  ASSERT_EQ(parts["parts"].size(), 2u);
  EXPECT_EQ(parts["parts"][0]["name"], "leg_left");
  int part_terms = 0;
  for (const auto& c : report["constraints"]) part_terms += c["functor"] == "part_side";
  EXPECT_GT(part_terms, 0);
  ExpectNotBlank(ReadPng(dir + "/penguin.png"), "penguin.png");
  // The offset places the mechanism: opened without the script, the hip board sits 20 mm forward
  // of where it sits with no offset. A yaw that is not a number is refused.
  auto open_at = [&](const std::string& name, const std::string& options) {
    EXPECT_EQ(RunCommand(kXvfb + kGui + " --template " + src + "/templates/windup.json --shape " + mesh +
                         " --shape-size 250 --shape-up y " + options + " --exit --screenshot " + dir + "/" + name +
                         ".png --report " + dir + "/" + name + ".json > " + dir + "/" + name + ".log 2>&1"),
              0) << "see " << dir << "/" << name << ".log";
    json r = ReadJson(dir + "/" + name + ".json");
    const json* board = Component(r, "hip_board");
    return board ? Eigen::Vector3d((*board)["position"][0].get<double>(), (*board)["position"][1].get<double>(),
                                   (*board)["position"][2].get<double>())
                 : Eigen::Vector3d::Constant(NAN);
  };
  Eigen::Vector3d centred = open_at("centred", ""), offset = open_at("offset", "--offset 20,0,0");
  EXPECT_NEAR((offset - centred).x(), 20, 1e-9);
  EXPECT_NEAR((offset - centred).y(), 0, 1e-9);
  // The segmented legs are drawn in their tint (teal for the first part, violet for the second):
  // the same view without the segmentation has next to none of those pixels.
  open_at("offset_segmented", "--offset 20,0,0 --segmentation " + src + "/templates/segmentations/windup_penguin.json");
  auto tinted = [](const Image& img) {
    int n = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        auto p = img.at(x, y);
        bool teal = p[1] > p[0] + 40 && p[2] > p[0] + 40, violet = p[2] > p[1] + 40 && p[0] > p[1] + 25;
        n += teal || violet;
      }
    return n;
  };
  int plain_tint = tinted(ReadPng(dir + "/offset.png")), part_tint = tinted(ReadPng(dir + "/offset_segmented.png"));
  EXPECT_GT(part_tint, 500) << "the legs are not drawn in their tints (" << plain_tint << " without the segmentation)";
  EXPECT_GT(part_tint, 10 * plain_tint + 100);
  EXPECT_NE(RunCommand(kGui + " --offset 1,2 > /dev/null 2>&1"), 0);
  EXPECT_NE(RunCommand(kGui + " --shape-yaw quarter > /dev/null 2>&1"), 0);
}

TEST_F(GuiTest, BadInputGivesAPlainMessageAndANonZeroExit) {
  std::string dir = ArtefactDir("bad_input");
  std::string log = dir + "/missing_shape.log";
  EXPECT_NE(RunCommand(kXvfb + kGui + " --shape " + dir + "/nowhere.obj --exit > " + log + " 2>&1"), 0);
  std::ifstream in(log);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("nowhere.obj"), std::string::npos) << text;
  std::ofstream(dir + "/bad_script.json") << R"({"edits": [{"drag": "no_such_part", "to": [0, 0, 0]}]})";
  log = dir + "/bad_script.log";
  EXPECT_NE(RunCommand(kXvfb + kGui + " --script " + dir + "/bad_script.json --exit > " + log + " 2>&1"), 0);
  std::ifstream in2(log);
  text.assign((std::istreambuf_iterator<char>(in2)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("no_such_part"), std::string::npos) << text;
  EXPECT_NE(RunCommand(kGui + " --size 10x10 > /dev/null 2>&1"), 0);
}

}  // namespace
