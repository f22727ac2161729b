#include "session/session.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "io/design_json.h"
#include "io/template_json.h"
#include "support/scratch.h"
#include "support/grid_cache.h"

namespace cogform {
namespace {

std::string Source(const std::string& p) { return std::string(COGFORM_SOURCE_DIR) + "/" + p; }

std::string GearTrainTextWithFreeModules();

TEST(Session, GearTrainInTheGearboxStaysInsideByEmbree) {
  auto s = Session::Open(Source("templates/gear_train.json"), Source("assets/gearbox.obj"), testing::WithSharedGridCache());
  ASSERT_TRUE(s.ok()) << s.error().message;
  Session& session = **s;
  int out = session.mechanism().IndexOf("axle_out");
  Eigen::Vector3d start = session.design().position(out);
  Edit drag{Edit::Kind::kDrag, out, {start + Eigen::Vector3d(0, 0, 3), start + Eigen::Vector3d(0, 0, 6)}, true};
  ASSERT_TRUE(session.Apply(drag).ok());
  for (const auto& step : session.log()) EXPECT_TRUE(step.report.accepted()) << step.action << ": " << step.report.message;
  ContainmentCheck c = session.VerifyContainment();
  EXPECT_TRUE(c.is_ok) << c.worst_component << " " << c.min_margin_mm;
  nlohmann::json j = DesignToJson(session);
  EXPECT_LE(j["summary"]["max_hard_residual"].get<double>(), 1e-6);
  EXPECT_TRUE(j["summary"]["containment_ok"].get<bool>());
  EXPECT_EQ(j["components"].size(), 8u);
}

TEST(Session, ADragByOffsetsIsTheDragToTheTargetsTheyMake) {
  auto absolute = Session::Open(Source("templates/gear_train.json"), Source("assets/gearbox.obj"), testing::WithSharedGridCache());
  auto offset = Session::Open(Source("templates/gear_train.json"), Source("assets/gearbox.obj"), testing::WithSharedGridCache());
  ASSERT_TRUE(absolute.ok() && offset.ok());
  int out = (*absolute)->mechanism().IndexOf("axle_out");
  Eigen::Vector3d start = (*absolute)->design().position(out);
  ASSERT_TRUE((*absolute)->Apply({Edit::Kind::kDrag, out, {start + Eigen::Vector3d(0, 0, 3), start + Eigen::Vector3d(1, 0, 6)}, true}).ok());
  Edit by{Edit::Kind::kDrag, out, {Eigen::Vector3d(0, 0, 3), Eigen::Vector3d(1, 0, 6)}, true};
  by.relative = true;
  ASSERT_TRUE((*offset)->Apply(by).ok());
  ASSERT_EQ((*absolute)->log().size(), (*offset)->log().size());
  for (size_t i = 0; i < (*absolute)->design().parts.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ((*absolute)->design().parts[i].x[k], (*offset)->design().parts[i].x[k]);
      EXPECT_EQ((*absolute)->design().parts[i].s[k], (*offset)->design().parts[i].s[k]);
    }
  EXPECT_GT(((*offset)->design().position(out) - start).norm(), 1.0);  // it moved
}

TEST(Session, RoundTeethLeavesWholeTeethAndAValidMechanism) {
  auto s = Session::Open(Source("templates/gear_train.json"), Source("assets/gearbox.obj"), testing::WithSharedGridCache());
  ASSERT_TRUE(s.ok()) << s.error().message;
  Session& session = **s;
  int gear = session.mechanism().IndexOf("gear_mid");
  ASSERT_TRUE(session.Apply({Edit::Kind::kSet, gear, {}, true, false, slot::kTeeth, 21.4}).ok());
  ASSERT_NEAR(session.design().parts[gear].s[slot::kTeeth], 21.4, 1e-6);
  ASSERT_TRUE(session.Apply({Edit::Kind::kRoundTeeth}).ok());
  for (size_t i = 0; i < session.mechanism().components.size(); ++i) {
    if (session.mechanism().components[i].kind != ComponentKind::kSpurGear) continue;
    double z = session.design().parts[i].s[slot::kTeeth];
    EXPECT_NEAR(z, std::round(z), 1e-6) << session.mechanism().components[i].id;
    EXPECT_TRUE(session.solver().IsFixed(static_cast<int>(i), slot::kTeeth));
  }
  double worst = 0;
  for (const auto& v : session.solver().Evaluate())
    if (v.term->is_hard) worst = std::max(worst, v.max_abs_residual);
  EXPECT_LE(worst, 1e-6);
  EXPECT_TRUE(session.VerifyContainment().is_ok);
}

TEST(Session, RoundTeethGivesEveryTrainOfMeshingGearsAPreferredModule) {
  // The gear train with free modules; the first train is moved to a module of 0.87 mm.
  std::string text = GearTrainTextWithFreeModules();
  std::string path = testing::ScratchPath("gear_train_free_modules.json");
  std::ofstream(path) << text;
  auto s = Session::Open(path, Source("assets/gearbox.obj"), testing::WithSharedGridCache());
  ASSERT_TRUE(s.ok()) << s.error().message;
  Session& session = **s;
  const MechanismTemplate& t = session.mechanism();
  const int pinion = t.IndexOf("pinion"), mid = t.IndexOf("gear_mid"), small = t.IndexOf("gear_small"), out = t.IndexOf("gear_out");
  ASSERT_TRUE(session.Apply({Edit::Kind::kSet, mid, {}, true, false, slot::kModule, 0.87}).ok());
  ASSERT_NEAR(session.design().parts[pinion].s[slot::kModule], 0.87, 1e-6);  // the mesh ties the modules
  const double ratio = session.design().parts[mid].s[slot::kTeeth] / session.design().parts[pinion].s[slot::kTeeth];
  ASSERT_TRUE(session.Apply({Edit::Kind::kRoundTeeth}).ok());
  const Design& d = session.design();
  const double m = d.parts[pinion].s[slot::kModule];
  EXPECT_TRUE(m == 0.8 || m == 0.9) << m;
  EXPECT_EQ(d.parts[mid].s[slot::kModule], m);
  EXPECT_TRUE(session.solver().IsFixed(pinion, slot::kModule));
  EXPECT_TRUE(session.solver().IsFixed(mid, slot::kModule));
  // The other train was at a preferred module already: it stays there.
  EXPECT_NEAR(d.parts[small].s[slot::kModule], 1.0, 1e-9);
  EXPECT_NEAR(d.parts[out].s[slot::kModule], 1.0, 1e-9);
  for (int g : {pinion, mid, small, out}) {
    EXPECT_TRUE(IsWholeTeeth(d.parts[g].s[slot::kTeeth])) << t.components[g].id;
    EXPECT_NEAR(d.parts[g].s[slot::kRadius], 0.5 * d.parts[g].s[slot::kModule] * d.parts[g].s[slot::kTeeth], 1e-6);
  }
  // The train's ratio moves by at most a tooth's worth.
  EXPECT_NEAR(d.parts[mid].s[slot::kTeeth] / d.parts[pinion].s[slot::kTeeth], ratio, 0.2);
  EXPECT_LE(session.solver().MaxHardResidual(), session.solver().options().hard_tolerance_mm);
  EXPECT_TRUE(session.VerifyContainment().is_ok);
  const std::string said = session.log().back().report.message;
  EXPECT_NE(said.find("module " + std::string(m == 0.8 ? "0.8" : "0.9") + " mm for pinion, gear_mid"), std::string::npos) << said;
}

TEST(Session, ShapeTooSmallGetsAPlainWarning) {
  SessionOptions o = testing::WithSharedGridCache();
  o.shape.size_mm = 20;  // the gearbox shrunk to 20 mm cannot hold an 80 mm gear train
  auto s = Session::Open(Source("templates/gear_train.json"), Source("assets/gearbox.obj"), o);
  ASSERT_TRUE(s.ok()) << s.error().message;
  ASSERT_FALSE((*s)->warnings().empty());
  EXPECT_NE((*s)->warnings().back().find("cannot fit"), std::string::npos);
}

std::string GearTrainText() {
  std::ifstream in(Source("templates/gear_train.json"));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The gear train with every module free in [0.6, 1.5] mm (and pitch radii down to 3 mm).
std::string GearTrainTextWithFreeModules() {
  std::string text = GearTrainText();
  for (auto [from, to] : {std::pair<std::string, std::string>{"\"module\": [1, 1]", "\"module\": [0.6, 1.5]"},
                          {"\"pitch_radius\": [4, 20]", "\"pitch_radius\": [3, 20]"}})
    for (size_t at; (at = text.find(from)) != std::string::npos;) text.replace(at, from.size(), to);
  return text;
}

TEST(Session, InitialStateOffTheManifoldIsRepairedAndReported) {
  // The output gear 0.3 mm out of its mesh: the loader reports it and projects it back.
  std::string text = GearTrainText();
  text.replace(text.find("[10, -9, 30]"), 12, "[10.3, -9, 30]");
  auto t = ParseTemplate(text, "nudged.json");
  ASSERT_TRUE(t.ok()) << t.error().message;
  auto s = Session::Open(std::move(*t), Source("assets/gearbox.obj"), testing::WithSharedGridCache());
  ASSERT_TRUE(s.ok()) << s.error().message;
  ASSERT_FALSE((*s)->warnings().empty());
  EXPECT_NE((*s)->warnings().front().find("repaired by projection"), std::string::npos) << (*s)->warnings().front();
  double worst = 0;
  for (const auto& v : (*s)->solver().Evaluate())
    if (v.term->is_hard) worst = std::max(worst, v.max_abs_residual);
  EXPECT_LE(worst, 1e-6);
}

TEST(Session, InitialStateThatCannotBeRepairedIsAnError) {
  // gear_mid with its pitch radius fixed at 10 mm but 25 teeth of module 1 (12.5 mm): no
  // projection can meet the module relation.
  std::string text = GearTrainText();
  auto at = text.find("\"id\": \"gear_mid\"");
  ASSERT_NE(at, std::string::npos);
  auto replace_after = [&](const std::string& from, const std::string& to) {
    auto where = text.find(from, at);
    ASSERT_NE(where, std::string::npos) << from;
    text.replace(where, from.size(), to);
  };
  replace_after("\"teeth\": 20", "\"teeth\": 25");
  replace_after("\"pitch_radius\": [4, 20]", "\"pitch_radius\": [10, 10]");
  replace_after("\"teeth\": [10, 40]", "\"teeth\": [25, 40]");
  auto t = ParseTemplate(text, "clash.json");
  ASSERT_TRUE(t.ok()) << t.error().message;
  auto s = Session::Open(std::move(*t), Source("assets/gearbox.obj"), testing::WithSharedGridCache());
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("cannot repair"), std::string::npos) << s.error().message;
  EXPECT_NE(s.error().message.find("gear_mid"), std::string::npos) << s.error().message;
}

TEST(Session, OpenMeshIsAnErrorNotACrash) {
  auto s = Session::Open(Source("templates/gear_train.json"), Source("tests/data/open_box.obj"), SessionOptions{});
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("open"), std::string::npos) << s.error().message;
}

}  // namespace
}  // namespace cogform

namespace cogform {
namespace {

// equal_linear_speed without "speed" (a documented form) compares each wheel with the first;
// both trains start at the same pinion, and Ceres aborted on that shared block before.
TEST(Session, EqualLinearSpeedWithoutATargetSpeedSolvesWithSharedGears) {
  std::ifstream in(std::string(COGFORM_SOURCE_DIR) + "/templates/drivetrain.json");
  nlohmann::json j = nlohmann::json::parse(in);
  for (auto& f : j["functional"])
    if (f["type"] == "equal_linear_speed") f.erase("speed");
  auto t = ParseTemplate(j.dump(), "drivetrain_no_speed.json");
  ASSERT_TRUE(t.ok()) << t.error().message;
  auto s = Session::Open(std::move(*t), std::string(COGFORM_SOURCE_DIR) + "/assets/car.obj", testing::WithSharedGridCache());
  ASSERT_TRUE(s.ok()) << s.error().message;
  ASSERT_TRUE((*s)->Apply({Edit::Kind::kSolve}).ok());
  EXPECT_LE((*s)->solver().MaxHardResidual(), 1e-6);
  auto speeds = (*s)->WheelSpeeds();
  ASSERT_EQ(speeds.size(), 2u);
  EXPECT_NEAR(speeds[0].second, speeds[1].second, 1e-6);
}

}  // namespace
}  // namespace cogform
