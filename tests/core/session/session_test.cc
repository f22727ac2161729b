#include "session/session.h"

#include <gtest/gtest.h>

#include "io/design_json.h"

namespace cogform {
namespace {

std::string Source(const std::string& p) { return std::string(COGFORM_SOURCE_DIR) + "/" + p; }

TEST(Session, GearTrainInTheGearboxStaysInsideByEmbree) {
  auto s = Session::Open(Source("templates/gear_train.json"), Source("assets/gearbox.obj"), SessionOptions{});
  ASSERT_TRUE(s.ok()) << s.error().message;
  Session& session = **s;
  int out = session.mechanism().IndexOf("axle_out");
  Eigen::Vector3d start = session.design().position(out);
  Edit drag{Edit::Kind::kDrag, out, {start + Eigen::Vector3d(0, 0, 3), start + Eigen::Vector3d(0, 0, 6)}, true};
  ASSERT_TRUE(session.Apply(drag).ok());
  for (const auto& step : session.log()) EXPECT_TRUE(step.report.is_accepted) << step.action << ": " << step.report.message;
  ContainmentCheck c = session.VerifyContainment();
  EXPECT_TRUE(c.is_ok) << c.worst_component << " " << c.min_margin_mm;
  nlohmann::json j = DesignToJson(session);
  EXPECT_LE(j["summary"]["max_hard_residual"].get<double>(), 1e-6);
  EXPECT_TRUE(j["summary"]["containment_ok"].get<bool>());
  EXPECT_EQ(j["components"].size(), 8u);
}

TEST(Session, ShapeTooSmallGetsAPlainWarning) {
  SessionOptions o;
  o.shape.size_mm = 20;  // the gearbox shrunk to 20 mm cannot hold an 80 mm gear train
  auto s = Session::Open(Source("templates/gear_train.json"), Source("assets/gearbox.obj"), o);
  ASSERT_TRUE(s.ok()) << s.error().message;
  ASSERT_FALSE((*s)->warnings().empty());
  EXPECT_NE((*s)->warnings().back().find("cannot fit"), std::string::npos);
}

TEST(Session, OpenMeshIsAnErrorNotACrash) {
  auto s = Session::Open(Source("templates/gear_train.json"), Source("tests/data/open_box.obj"), SessionOptions{});
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("open"), std::string::npos) << s.error().message;
}

}  // namespace
}  // namespace cogform
