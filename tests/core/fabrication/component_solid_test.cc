#include "fabrication/component_solid.h"

#include <gtest/gtest.h>

#include "geometry/mesh_check.h"
#include "io/template_json.h"

namespace cogform {
namespace {

MechanismTemplate Load(const std::string& path) {
  auto t = LoadTemplate(std::string(COGFORM_SOURCE_DIR) + "/" + path);
  EXPECT_TRUE(t.ok()) << (t.ok() ? "" : t.error().message);
  return t.ok() ? *t : MechanismTemplate{};
}

// Every kind the templates use builds closed, outward solids that their envelope holds.
TEST(ComponentSolid, EveryComponentOfEveryTemplateIsAClosedSolidInsideItsEnvelope) {
  for (const char* path : {"templates/drivetrain.json", "templates/rotors.json", "templates/windup.json",
                           "templates/tapping.json", "tests/data/four_bar.json", "tests/data/slider_crank.json",
                           "tests/data/elliptic_pair.json", "tests/data/bevel_pair.json"}) {
    MechanismTemplate t = Load(path);
    Design d = Design::FromTemplate(t);
    auto plans = PlanSolids(t, d, FabOptions(), t.fabrication.min_gap);
    ASSERT_TRUE(plans.ok()) << path << ": " << plans.error().message;
    for (size_t i = 0; i < t.components.size(); ++i) {
      auto solid = BuildSolid(t, d, static_cast<int>(i), (*plans)[i], FabOptions());
      ASSERT_TRUE(solid.ok()) << path << " " << t.components[i].id << ": " << solid.error().message;
      if (!(*plans)[i].is_printed) {
        EXPECT_TRUE(solid->empty());
        continue;
      }
      ASSERT_FALSE(solid->empty()) << t.components[i].id;
      std::vector<Primitive> env = SolidEnvelope(t, d, static_cast<int>(i), (*plans)[i], solid->shells);
      for (const auto& shell : solid->shells) {
        MeshCheck c = CheckMesh(shell);
        EXPECT_TRUE(c.is_valid_solid()) << path << " " << t.components[i].id << ": " << c.Describe();
        for (const auto& v : shell.vertices) {
          double inside = 1e9;
          for (const auto& e : env) inside = std::min(inside, e.Distance(v));
          ASSERT_LE(inside, 1e-6) << t.components[i].id << " pokes out of its envelope";
        }
      }
      // A shell given exactly as a solid of revolution is the mesh made round: every vertex on
      // its surface, inside its box.
      for (const RevolvedShell& r : solid->revolved) {
        ASSERT_LT(r.shell, solid->shells.size());
        Box3 box = r.Bounds();
        for (const auto& v : solid->shells[r.shell].vertices) {
          ASSERT_NEAR(r.Distance(v), 0, 1e-6) << t.components[i].id;
          ASSERT_TRUE(((v.array() >= box.min.array() - 1e-9) && (v.array() <= box.max.array() + 1e-9)).all()) << t.components[i].id;
        }
      }
    }
  }
}

TEST(ComponentSolid, FractionalTeethAreRefusedByName) {
  MechanismTemplate t = Load("templates/drivetrain.json");
  Design d = Design::FromTemplate(t);
  int g = t.IndexOf("gear_a");
  d.parts[g].s[slot::kTeeth] = 20.496;
  auto plans = PlanSolids(t, d, FabOptions(), 0.4);
  ASSERT_FALSE(plans.ok());
  EXPECT_NE(plans.error().message.find("gear 'gear_a' has 20.496 teeth"), std::string::npos) << plans.error().message;
}

TEST(ComponentSolid, APinionIsShiftedAndItsGearTheOtherWay) {
  MechanismTemplate t = Load("templates/gear_train.json");
  Design d = Design::FromTemplate(t);
  auto plans = PlanSolids(t, d, FabOptions(), 0.4);
  ASSERT_TRUE(plans.ok());
  const SolidPlan &pinion = (*plans)[t.IndexOf("pinion")], &gear = (*plans)[t.IndexOf("gear_mid")];
  // 10 teeth would want 1 - 10/17 = 0.41; the 20-tooth gear gives up only 20/17 - 1 = 0.18.
  EXPECT_NEAR(pinion.shift, 20.0 / 17 - 1, 1e-9);
  EXPECT_NEAR(gear.shift, -pinion.shift, 1e-12);
}

TEST(ComponentSolid, BevelPairsShareTheirApex) {
  MechanismTemplate t = Load("tests/data/bevel_pair.json");
  Design d = Design::FromTemplate(t);
  auto plans = PlanSolids(t, d, FabOptions(), 0.4);
  ASSERT_TRUE(plans.ok());
  const SolidPlan &a = (*plans)[t.IndexOf("bevel_in")], &b = (*plans)[t.IndexOf("bevel_out")];
  EXPECT_LT((a.apex - b.apex).norm(), 1e-6);
  EXPECT_LT((a.apex - Eigen::Vector3d(0, 10, 30)).norm(), 1e-6);
  EXPECT_NEAR(a.pitch_angle + b.pitch_angle, M_PI / 2, 1e-12);
  EXPECT_NEAR(std::tan(a.pitch_angle), 12.0 / 24.0, 1e-12);
}

TEST(ComponentSolid, IdenticalEllipticGearsGetTheSameOddTeeth) {
  MechanismTemplate t = Load("tests/data/elliptic_pair.json");
  Design d = Design::FromTemplate(t);
  auto plans = PlanSolids(t, d, FabOptions(), 0.4);
  ASSERT_TRUE(plans.ok());
  std::vector<int> teeth;
  for (size_t i = 0; i < t.components.size(); ++i)
    if (t.components[i].kind == ComponentKind::kEllipticGear) teeth.push_back((*plans)[i].teeth);
  ASSERT_EQ(teeth.size(), 2u);
  EXPECT_EQ(teeth[0], teeth[1]);
  EXPECT_EQ(teeth[0] % 2, 1);
}

}  // namespace
}  // namespace cogform
