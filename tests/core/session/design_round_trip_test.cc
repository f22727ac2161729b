// design.json written by DesignToJson reads back to the same design (io/design_reader).
#include <gtest/gtest.h>

#include "io/design_json.h"
#include "io/design_reader.h"
#include "session/session.h"
#include "support/grid_cache.h"

namespace cogform {
namespace {

std::string Source(const std::string& p) { return std::string(COGFORM_SOURCE_DIR) + "/" + p; }

TEST(DesignRoundTrip, WrittenAndReadBackExactly) {
  auto s = Session::Open(Source("templates/gear_train.json"), Source("assets/gearbox.obj"), testing::WithSharedGridCache());
  ASSERT_TRUE(s.ok()) << s.error().message;
  Session& session = **s;
  int out = session.mechanism().IndexOf("axle_out");
  Eigen::Vector3d start = session.design().position(out);
  ASSERT_TRUE(session.Apply({Edit::Kind::kDrag, out, {start + Eigen::Vector3d(0, 0, 2)}, true}).ok());
  ASSERT_TRUE(session.Apply({Edit::Kind::kSet, session.mechanism().IndexOf("gear_out"), {}, true, true, slot::kTeeth, 21}).ok());
  std::string text = DesignToJson(session).dump(2);
  auto back = ParseDesign(text, "design.json", session.mechanism());
  ASSERT_TRUE(back.ok()) << back.error().message;
  const Design& d = session.design();
  for (size_t i = 0; i < d.parts.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(back->design.parts[i].x[k], d.parts[i].x[k]);
      EXPECT_EQ(back->design.parts[i].d[k], d.parts[i].d[k]);
    }
    for (int k = 0; k < kScalarCount; ++k)
      if (k < static_cast<int>(KindInfo(session.mechanism().components[i].kind).scalars.size()))
        EXPECT_EQ(back->design.parts[i].s[k], d.parts[i].s[k]);
  }
  ASSERT_EQ(back->design.user.size(), 1u);
  EXPECT_EQ(back->design.user[0].target, d.user[0].target);
  ASSERT_EQ(back->fixed.size(), 1u);
  EXPECT_EQ(back->fixed[0].value, 21);
}

TEST(DesignRoundTrip, BadDesignsNameThePath) {
  auto t = Session::Open(Source("templates/gear_train.json"), Source("assets/gearbox.obj"), testing::WithSharedGridCache());
  ASSERT_TRUE(t.ok());
  const MechanismTemplate& m = (*t)->mechanism();
  nlohmann::json j = DesignToJson(**t);
  nlohmann::json missing = j;
  missing["components"].erase(missing["components"].begin() + 2);
  auto e1 = ParseDesign(missing.dump(), "d.json", m);
  ASSERT_FALSE(e1.ok());
  EXPECT_NE(e1.error().message.find("component 'pinion' of the template is missing"), std::string::npos) << e1.error().message;
  nlohmann::json wrong = j;
  wrong["components"][1]["type"] = "wheel";
  auto e2 = ParseDesign(wrong.dump(), "d.json", m);
  ASSERT_FALSE(e2.ok());
  EXPECT_NE(e2.error().message.find("d.json: components[1].type"), std::string::npos) << e2.error().message;
  nlohmann::json nan = j;
  nan["components"][0]["parameters"]["length"] = "NaN";
  EXPECT_FALSE(ParseDesign(nan.dump(), "d.json", m).ok());
}

}  // namespace
}  // namespace cogform

namespace cogform {
namespace {

// A design written before the axis frame was taken from down has no "axis_frame", and its phases
// are in the old frame: for a part turning about +x that frame was u = +z, v = -y (d x Y), half a
// turn from today's u = -z, v = +y. TAPPING's disks and elliptic gears turn about +x; read back,
// each points where it pointed, at the phase its bounds fix.
TEST(DesignRoundTrip, ADesignWrittenBeforeTheDownFrameKeepsWhereItsCranksPoint) {
  auto s = Session::Open(Source("templates/tapping.json"), Source("assets/pickup.obj"), testing::WithSharedGridCache());
  ASSERT_TRUE(s.ok()) << s.error().message;
  const MechanismTemplate& m = (*s)->mechanism();
  nlohmann::json j = DesignToJson(**s);
  ASSERT_EQ(j["axis_frame"], "down");
  nlohmann::json legacy = j;
  legacy.erase("axis_frame");
  int phased = 0;
  for (auto& c : legacy["components"]) {
    if (c["type"] != "driving_disk" && c["type"] != "elliptic_gear") continue;
    ASSERT_NEAR(c["axis"][0].get<double>(), 1, 1e-9) << "the case is a part on +x";
    c["parameters"]["phase"] = c["parameters"]["phase"].get<double>() + M_PI;
    ++phased;
  }
  ASSERT_EQ(phased, 10);
  auto back = ParseDesign(legacy.dump(), "old_design.json", m);
  ASSERT_TRUE(back.ok()) << back.error().message;
  for (size_t i = 0; i < m.components.size(); ++i) {
    const auto kind = m.components[i].kind;
    if (kind == ComponentKind::kDrivingDisk || kind == ComponentKind::kEllipticGear)
      EXPECT_NEAR(back->design.parts[i].s[slot::kPhase], (*s)->design().parts[i].s[slot::kPhase], 1e-12) << m.components[i].id;
  }

  nlohmann::json unknown = j;
  unknown["axis_frame"] = "x";
  auto e1 = ParseDesign(unknown.dump(), "d.json", m);
  ASSERT_FALSE(e1.ok());
  EXPECT_NE(e1.error().message.find("d.json: axis_frame: this build measures phases from \"down\", not from \"x\""), std::string::npos)
      << e1.error().message;
  unknown["axis_frame"] = 5;
  auto e2 = ParseDesign(unknown.dump(), "d.json", m);
  ASSERT_FALSE(e2.ok());
  EXPECT_NE(e2.error().message.find("d.json: axis_frame"), std::string::npos) << e2.error().message;
}

}  // namespace
}  // namespace cogform
