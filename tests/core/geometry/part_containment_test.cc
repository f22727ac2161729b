// Containment per part of a segmented shape: a sphere of radius 50 with its top cap (z >= 80) cut
// off as a moving part held by the slider-crank's handle.
#include "geometry/part_containment.h"

#include <gtest/gtest.h>

#include "io/template_json.h"
#include "support/shapes.h"

namespace cogform {
namespace {

class PartContainmentTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto loaded = LoadTemplate(std::string(COGFORM_SOURCE_DIR) + "/tests/data/slider_crank.json");
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    t = *loaded;
    for (auto& c : t.components) c.is_inside = false;
    guide = t.IndexOf("guide"), hand = t.IndexOf("hand");
    t.components[guide].is_inside = true;  // the only body part checked
    ShapeOptions o;
    o.yaw_deg = 0;
    auto s = PrepareTargetShape(testing::MakeSphere(50, 4), "sphere", o, {1, 1, 1});
    ASSERT_TRUE(s.ok()) << s.error().message;
    shape = std::move(*s);
    ShapePart cap;
    cap.name = "cap";
    cap.handles = {hand};
    cap.planes = {{Eigen::Vector3d(0, 0, 80), Eigen::Vector3d::UnitZ()}};
    seg.parts = {cap};
    seg.face_part = LabelFacesByPlanes(shape->mesh, seg.parts);
    design = Design::FromTemplate(t);
  }
  void Place(int i, const Eigen::Vector3d& at) {
    for (int k = 0; k < 3; ++k) design.parts[i].x[k] = at[k];
  }
  const PartContainment& Of(const PartContainmentCheck& c, const std::string& id) {
    for (const auto& pc : c.components)
      if (pc.component == id) return pc;
    ADD_FAILURE() << id << " was not checked";
    return c.components.front();
  }
  MechanismTemplate t;
  int guide = -1, hand = -1;
  std::unique_ptr<TargetShape> shape;
  ShapeSegmentation seg;
  Design design;
};

TEST_F(PartContainmentTest, FacesAboveTheCutBelongToTheCap) {
  int cap = 0, body = 0;
  for (size_t f = 0; f < shape->mesh.triangles.size(); ++f) {
    const auto& tri = shape->mesh.triangles[f];
    double z = (shape->mesh.vertices[tri[0]].z() + shape->mesh.vertices[tri[1]].z() + shape->mesh.vertices[tri[2]].z()) / 3;
    EXPECT_EQ(seg.face_part[f], z >= 80 ? 0 : -1) << "face " << f << " at z " << z;
    (seg.face_part[f] == 0 ? cap : body)++;
  }
  EXPECT_GT(cap, 0);
  EXPECT_GT(body, cap);
}

TEST_F(PartContainmentTest, EachComponentMustLieInItsOwnPart) {
  Place(hand, {0, 0, 92});  // the handle (4 mm radius, 6 long) well inside the cap
  Place(guide, {0, 0, 50});
  PartContainmentCheck ok = CheckPartContainment(t, *shape, seg, design);
  EXPECT_TRUE(ok.is_ok) << ok.message;
  EXPECT_EQ(Of(ok, "hand").part, "cap");
  EXPECT_EQ(Of(ok, "guide").part, "body");
  EXPECT_GT(Of(ok, "hand").samples, 10);
  EXPECT_EQ(ok.components.size(), 2u);  // the not-inside parts of the template are not checked

  Place(hand, {0, 0, 55});  // the handle down in the body
  PartContainmentCheck low = CheckPartContainment(t, *shape, seg, design);
  EXPECT_FALSE(low.is_ok);
  EXPECT_EQ(Of(low, "hand").in_other_part, Of(low, "hand").samples);
  EXPECT_EQ(Of(low, "hand").other_part, "body");
  EXPECT_NE(low.message.find("hand belongs to cap but"), std::string::npos) << low.message;
  EXPECT_NE(low.message.find("lie in body"), std::string::npos) << low.message;

  Place(hand, {0, 0, 92});
  Place(guide, {0, 0, 92});  // a body part up in the cap
  PartContainmentCheck high = CheckPartContainment(t, *shape, seg, design);
  EXPECT_FALSE(high.is_ok);
  EXPECT_EQ(Of(high, "guide").other_part, "cap");

  Place(guide, {0, 0, 50});
  Place(hand, {0, 0, 130});  // above the sphere
  PartContainmentCheck out = CheckPartContainment(t, *shape, seg, design);
  EXPECT_FALSE(out.is_ok);
  EXPECT_EQ(Of(out, "hand").outside_shape, Of(out, "hand").samples);
  EXPECT_NE(out.message.find("outside the shape"), std::string::npos) << out.message;
}

}  // namespace
}  // namespace cogform
