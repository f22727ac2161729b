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
