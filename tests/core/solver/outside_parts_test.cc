// Parts kept outside the shape (FORMAT.md "outside"): read from the template, held by the solver
// as a soft energy like containment, and measured by Embree's exact distance.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>

#include "geometry/containment_check.h"
#include "io/mesh_io.h"
#include "io/template_json.h"
#include "session/session.h"
#include "support/shapes.h"
#include "support/scratch.h"
#include "support/grid_cache.h"

namespace cogform {
namespace {

// A shaft standing in a 100 x 100 x 60 mm box: a gear on it inside, a propeller flush with its
// top end, meant to turn above the box. At the start the propeller is still in the box's top.
std::string PropellerTemplate(const std::string& outside) {
  return R"({"name": "PROP",
  "fabrication": {"shell_thickness": 1.2, "min_gap": 0.4, "min_teeth": 8, "gear_module": 1.0},
  "components": [
    {"id": "shaft", "type": "axle", "position": [0, 0, 38], "axis": [0, 0, 1], "radius": 1.5, "length": 40,
     "bounds": {"radius": [1.5, 1.5], "length": [20, 150]}},
    {"id": "gear", "type": "spur_gear", "position": [0, 0, 30], "axis": [0, 0, 1], "inside": true,
     "pitch_radius": 10, "thickness": 4, "teeth": 20, "module": 1,
     "bounds": {"pitch_radius": [10, 10], "thickness": [4, 4], "teeth": [20, 20], "module": [1, 1]}},
    {"id": "propeller", "type": "propeller", "position": [0, 0, 56.5], "axis": [0, 0, 1])" + outside + R"(,
     "radius": 20, "thickness": 3, "bounds": {"radius": [20, 20], "thickness": [3, 3]}}
  ],
  "connections": [
    {"type": "FIX", "a": "gear", "b": "shaft"},
    {"type": "FIX", "a": "propeller", "b": "shaft", "at": "end+"}
  ],
  "functional": [], "drivers": []})";
}

std::string Write(const std::string& name, const std::string& text) {
  std::string path = testing::ScratchPath(name);
  std::ofstream(path) << text;
  return path;
}

std::string BoxShape() {
  std::string path = testing::ScratchPath("outside_box.obj");
  EXPECT_TRUE(WriteObj(testing::MakeBox({-50, -50, 0}, {50, 50, 60}), path).ok());
  return path;
}

TEST(OutsideParts, TheTemplateSaysWhichPartsAndRefusesWhatCannotBe) {
  auto t = ParseTemplate(PropellerTemplate(R"(, "outside": true)"), "prop.json");
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_TRUE(t->components[t->IndexOf("propeller")].is_outside);
  EXPECT_FALSE(t->components[t->IndexOf("shaft")].is_outside);
  EXPECT_TRUE(HasOutsideParts(*t));
  auto both = ParseTemplate(PropellerTemplate(R"(, "outside": true, "inside": true)"), "prop.json");
  ASSERT_FALSE(both.ok());
  EXPECT_NE(both.error().message.find("components[2].outside: a part cannot be both inside and outside"), std::string::npos)
      << both.error().message;
  auto word = ParseTemplate(PropellerTemplate(R"(, "outside": "yes")"), "prop.json");
  ASSERT_FALSE(word.ok());
  EXPECT_NE(word.error().message.find("components[2].outside: expected true or false"), std::string::npos);
  std::string shaft = PropellerTemplate("");
  shaft.replace(shaft.find("\"radius\": 1.5, \"length\": 40,"), 0, "\"outside\": true, ");
  auto slender = ParseTemplate(shaft, "prop.json");
  ASSERT_FALSE(slender.ok());
  EXPECT_NE(slender.error().message.find("components[0].outside: only wide parts"), std::string::npos)
      << slender.error().message;
}

TEST(OutsideParts, TheCheckMeasuresTheExactGapBelowAPropellerAboveTheShape) {
  auto s = Session::Open(Write("cogform_prop_out.json", PropellerTemplate(R"(, "outside": true)")), BoxShape(), testing::WithSharedGridCache());
  ASSERT_TRUE(s.ok()) << s.error().message;
  const MechanismTemplate& t = (*s)->mechanism();
  int prop = t.IndexOf("propeller");
  // Lift the whole part by hand: its lower face (z - 1.5) is 2.5 mm over the box's top (60).
  Design d = (*s)->design();
  Eigen::Vector3d where = d.position(prop);
  d.SetPosition(prop, Eigen::Vector3d(where.x(), where.y(), 64));
  ContainmentCheck above = CheckOutside(t, (*s)->shape(), d);
  ASSERT_EQ(above.margins.size(), 1u);
  EXPECT_NEAR(above.min_margin_mm, 64 - 1.5 - 60 - t.fabrication.min_gap, 1e-6);
  EXPECT_TRUE(above.is_ok);
  // Sunk into the box its outer half is inside: the margin is how far, and the check fails.
  d.SetPosition(prop, Eigen::Vector3d(where.x(), where.y(), 55));
  ContainmentCheck sunk = CheckOutside(t, (*s)->shape(), d);
  EXPECT_FALSE(sunk.is_ok);
  EXPECT_EQ(sunk.worst_component, "propeller");
  EXPECT_LT(sunk.min_margin_mm, -5);
}

TEST(OutsideParts, TheSolverLiftsThePropellerOutAndKeepsTheGearIn) {
  auto held = Session::Open(Write("cogform_prop_out.json", PropellerTemplate(R"(, "outside": true)")), BoxShape(), testing::WithSharedGridCache());
  ASSERT_TRUE(held.ok()) << held.error().message;
  EXPECT_FALSE((*held)->VerifyOutside().is_ok);  // the start: the propeller in the box's top
  ASSERT_TRUE((*held)->Apply({Edit::Kind::kSolve}).ok());
  ContainmentCheck out = (*held)->VerifyOutside();
  EXPECT_TRUE(out.is_ok) << out.worst_component << " " << out.min_margin_mm;
  EXPECT_TRUE((*held)->VerifyContainment().is_ok);
  EXPECT_LE((*held)->solver().MaxHardResidual(), (*held)->solver().options().hard_tolerance_mm);
  // Without the flag nothing asks the propeller out: the same solve leaves it in the box.
  auto free = Session::Open(Write("cogform_prop_in.json", PropellerTemplate("")), BoxShape(), testing::WithSharedGridCache());
  ASSERT_TRUE(free.ok()) << free.error().message;
  ASSERT_TRUE((*free)->Apply({Edit::Kind::kSolve}).ok());
  int prop = (*free)->mechanism().IndexOf("propeller");
  EXPECT_LT((*free)->design().position(prop).z(), 60);
  EXPECT_TRUE((*free)->VerifyOutside().margins.empty());
}

// A part flush with its shaft's end is carried from one face: the other (FreeFace) must clear the
// shape as a whole, hub included. A propeller whose hub sat in the top of a dome would have its
// turn cut through the dome and leave the cap over the hub loose in the print.
TEST(OutsideParts, TheFaceNothingIsAttachedToMustClearTheShapeHubIncluded) {
  auto t = ParseTemplate(PropellerTemplate(R"(, "outside": true)"), "prop.json");
  ASSERT_TRUE(t.ok()) << t.error().message;
  const int prop = t->IndexOf("propeller"), gear = t->IndexOf("gear");
  Design d = Design::FromTemplate(*t);
  EXPECT_EQ(FreeFace(*t, d, prop), 1);   // flush with the top of the shaft: its top face is free
  EXPECT_EQ(FreeFace(*t, d, gear), 0);   // the shaft runs through the gear
  for (int k = 0; k < 3; ++k) d.parts[prop].d[k] = -d.parts[prop].d[k];
  EXPECT_EQ(FreeFace(*t, d, prop), -1);  // the same face, with the part's axis turned over
  // The free face's hub and inner ring are sampled; the attached face's are not.
  auto top = OutsideSamples(ComponentKind::kPropeller, 3, 20, 1, 1);
  auto plain = OutsideSamples(ComponentKind::kPropeller, 3, 20, 1, 0);
  auto inner = [](const std::vector<SampleCoefficients>& v, double along) {
    return std::count_if(v.begin(), v.end(), [&](const SampleCoefficients& c) { return c.radial < 0.5 && c.along == along; });
  };
  EXPECT_EQ(inner(plain, 1), 0);
  EXPECT_GT(inner(top, 1), 0);
  EXPECT_EQ(inner(top, -1), 0);

  // A dome of radius 12 under the propeller (radius 20): its outer half is clear of the dome,
  // and its top face's centre is 0.5 mm inside it. The exact check fails it by about that.
  std::string dome = testing::ScratchPath("outside_dome.obj");
  ASSERT_TRUE(WriteObj(testing::MakeSphere(12, 5), dome).ok());
  SessionOptions coarse;
  coarse.shape.grid.max_voxels_per_side = 64;  // the check is exact (Embree); the field is not read
  auto s = Session::Open(Write("cogform_prop_dome.json", PropellerTemplate(R"(, "outside": true)")), dome,
                         testing::WithSharedGridCache(coarse));
  ASSERT_TRUE(s.ok()) << s.error().message;
  Design on = (*s)->design();
  const double top_of_dome = BoundingBox((*s)->shape().mesh).max.z();
  Eigen::Vector3d centre = BoundingBox((*s)->shape().mesh).center();
  on.SetPosition(prop, Eigen::Vector3d(centre.x(), centre.y(), top_of_dome - 0.5 - 1.5));
  for (int k = 0; k < 3; ++k) on.parts[prop].d[k] = k == 2 ? 1 : 0;
  ContainmentCheck check = CheckOutside((*s)->mechanism(), (*s)->shape(), on);
  EXPECT_FALSE(check.is_ok);
  EXPECT_NEAR(check.min_margin_mm, -0.5 - (*s)->mechanism().fabrication.min_gap, 0.1);
  // The solver's energy holds the hub out; the fit's screening, which ranks placements before the
  // solve lengthens their shafts, leaves it out.
  const MechanismSolver& solver = (*s)->solver();
  EXPECT_LT(solver.ContainmentEnergyBelow(on, std::numeric_limits<double>::infinity()), solver.ContainmentEnergyAt(on));
}

}  // namespace
}  // namespace cogform
