// A session opened with a segmentation: the solver gets containment per part, design.json reports
// it, a saved session reopens with it, and a missing file is an error that names it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/design_json.h"
#include "io/mesh_io.h"
#include "io/session_file.h"
#include "kinematics/forward_simulation.h"
#include "session/session.h"
#include "support/shapes.h"
#include "support/scratch.h"
#include "support/grid_cache.h"

namespace cogform {
namespace {

namespace fs = std::filesystem;

struct SessionWithSegmentation : public ::testing::Test {
  void SetUp() override {
    dir = fs::path(testing::ScratchPath("session_seg"));
    fs::create_directories(dir);
    ASSERT_TRUE(WriteObj(testing::MakeSphere(100, 3), (dir / "ball.obj").string()).ok());
    // Where the slider-crank's hand is placed in the ball: the arm is cut off 5 mm before it.
    auto plain = Open();
    ASSERT_TRUE(plain.ok()) << plain.error().message;
    const auto& s = **plain;
    hand_x = s.design().position(s.mechanism().IndexOf("hand")).x();
    std::ofstream(dir / "seg.json") << R"({"parts": [{"name": "arm", "handles": ["hand"],
      "planes": [{"point": [)" << hand_x - 5 << R"(, 0, 0], "normal": [1, 0, 0]}]}]})";
  }
  Result<std::unique_ptr<Session>> Open(const std::string& segmentation = "") {
    SessionOptions o = testing::WithSharedGridCache();
    o.segmentation_path = segmentation;
    return Session::Open(std::string(COGFORM_SOURCE_DIR) + "/tests/data/slider_crank.json", (dir / "ball.obj").string(), o);
  }
  static int PartTerms(const Session& s) {
    int n = 0;
    for (const auto& v : s.solver().Evaluate()) n += v.term->functor == "part_side";
    return n;
  }
  fs::path dir;
  double hand_x = 0;
};

TEST_F(SessionWithSegmentation, TheSolverKeepsThePartAndDesignJsonReportsIt) {
  auto opened = Open((dir / "seg.json").string());
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  Session& s = **opened;
  ASSERT_NE(s.segmentation(), nullptr);
  EXPECT_EQ(s.segmentation()->parts.at(0).name, "arm");
  EXPECT_EQ(PartTerms(s), 1);  // the hand inside the arm; no component of the slider-crank is inside the body
  nlohmann::json j = DesignToJson(s);
  const auto& parts = j["summary"]["part_containment"];
  EXPECT_TRUE(parts["ok"].get<bool>()) << parts["message"];
  EXPECT_EQ(parts["parts"][0]["name"], "arm");

  std::string path = (dir / "s.cogform.json").string();
  ASSERT_TRUE(SaveSessionFile(path, s, nlohmann::json()).ok());
  auto back = OpenSessionFile(path, nullptr, testing::SharedGridStore());
  ASSERT_TRUE(back.ok()) << back.error().message;
  ASSERT_NE((*back)->segmentation(), nullptr);
  EXPECT_EQ(PartTerms(**back), 1);
}

// Simulated with the segmentation, the arm rides on the hand: each sample's pose puts the hand
// where the slider put it, moves every point of the arm rigidly, and the arm goes through the
// slider's 20 mm stroke (what the editor draws while playing the motion back).
TEST_F(SessionWithSegmentation, TheArmRidesOnTheHandThroughTheStroke) {
  auto opened = Open((dir / "seg.json").string());
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  const Session& s = **opened;
  SimulationOptions o;
  o.segmentation = s.segmentation();
  auto sim = SimulateMechanism(s.mechanism(), s.design(), &s.shape(), o);
  ASSERT_TRUE(sim.ok()) << sim.error().message;
  ASSERT_EQ(sim->runs.front().parts.size(), 1u);
  const PartMotion& arm = sim->runs.front().parts.front();
  EXPECT_EQ(arm.part, "arm");
  Eigen::Vector3d p(hand_x + 10, 3, -2), q(hand_x + 25, -4, 6);
  double lo = 1e300, hi = -1e300;
  for (int i = 0; i < static_cast<int>(arm.handle.size()); ++i) {
    EXPECT_LT((arm.At(i, arm.handle_at_design) - arm.handle[i]).norm(), 1e-9) << i;
    EXPECT_NEAR((arm.At(i, p) - arm.At(i, q)).norm(), (p - q).norm(), 1e-9) << i;
    lo = std::min(lo, arm.At(i, p).x()), hi = std::max(hi, arm.At(i, p).x());
  }
  EXPECT_NEAR(hi - lo, 20, 0.1);
}

TEST_F(SessionWithSegmentation, AMissingSegmentationFileIsAnErrorThatNamesIt) {
  auto opened = Open((dir / "nowhere.json").string());
  ASSERT_FALSE(opened.ok());
  EXPECT_NE(opened.error().message.find("nowhere.json"), std::string::npos) << opened.error().message;
}

}  // namespace
}  // namespace cogform
