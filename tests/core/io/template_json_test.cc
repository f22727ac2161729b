#include "io/template_json.h"
#include "io/json_util.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace cogform {
namespace {

std::string DrivetrainText() {
  std::ifstream in(std::string(COGFORM_SOURCE_DIR) + "/templates/drivetrain.json");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Replaces the first occurrence of from with to (the test's edit of a valid template).
std::string Edit(std::string text, const std::string& from, const std::string& to) {
  auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

std::string ErrorOf(const std::string& text) {
  auto t = ParseTemplate(text, "t.json");
  EXPECT_FALSE(t.ok());
  return t.ok() ? "" : t.error().message;
}

TEST(TemplateJson, DrivetrainLoadsWithThePapersCounts) {
  auto t = ParseTemplate(DrivetrainText(), "drivetrain.json");
  ASSERT_TRUE(t.ok()) << t.error().message;
  int axles = 0, gears = 0, wheels = 0, motors = 0, steering = 0, ground = 0, inside = 0;
  for (const auto& c : t->components) {
    axles += c.kind == ComponentKind::kAxle;
    gears += c.kind == ComponentKind::kSpurGear;
    wheels += c.kind == ComponentKind::kWheel;
    motors += c.kind == ComponentKind::kMotor;
    steering += c.kind == ComponentKind::kSteering;
    ground += c.kind == ComponentKind::kGroundPlane;
    inside += c.is_inside;
  }
  EXPECT_EQ(t->components.size(), 18u);
  EXPECT_EQ(axles, 6);
  EXPECT_EQ(gears, 4);
  EXPECT_EQ(wheels, 4);
  EXPECT_EQ(motors, 2);
  EXPECT_EQ(steering, 1);
  EXPECT_EQ(ground, 1);
  EXPECT_GT(inside, 0);
  EXPECT_EQ(t->drivers.size(), 2u);
}

TEST(TemplateJson, BrokenJsonNamesLineAndColumn) {
  std::string e = ErrorOf("{\n  \"components\": [\n    {\"id\": \"a\",, }\n  ]\n}\n");
  EXPECT_NE(e.find("t.json:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("invalid JSON"), std::string::npos) << e;
}

TEST(TemplateJson, NanAndOverflowAreInvalidJsonNotACrash) {
  EXPECT_NE(ErrorOf(Edit(DrivetrainText(), "\"radius\": 20,", "\"radius\": NaN,")).find("invalid JSON"), std::string::npos);
  std::string e = ErrorOf(Edit(DrivetrainText(), "\"radius\": 20,", "\"radius\": 1e999,"));
  EXPECT_NE(e.find("t.json: invalid JSON (number overflow"), std::string::npos) << e;
  std::string s = ErrorOf(Edit(DrivetrainText(), "\"radius\": 20,", "\"radius\": \"big\","));
  EXPECT_NE(s.find("components[2].radius: expected a number"), std::string::npos) << s;
}

TEST(TemplateJson, UnknownTypeListsTheKnownOnes) {
  std::string e = ErrorOf(Edit(DrivetrainText(), "\"type\": \"wheel\"", "\"type\": \"wheeel\""));
  EXPECT_NE(e.find("components[2].type: unknown component type 'wheeel'"), std::string::npos) << e;
  EXPECT_NE(e.find("spur_gear"), std::string::npos);
}

TEST(TemplateJson, DanglingIdInAConnection) {
  std::string e = ErrorOf(Edit(DrivetrainText(), "\"b\": \"axle_mid\"", "\"b\": \"axle_middle\""));
  EXPECT_NE(e.find("connections[3].b: no component has id 'axle_middle'"), std::string::npos) << e;
}

TEST(TemplateJson, WrongVectorSizeMissingParameterAndZeroAxis) {
  EXPECT_NE(ErrorOf(Edit(DrivetrainText(), "\"position\": [55, 0, 20]", "\"position\": [55, 0]"))
                .find("components[1].position: expected 3 numbers, got 2"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Edit(DrivetrainText(), "\"radius\": 1.5, \"length\": 80,", "\"radius\": 1.5,"))
                .find("components[1].length: missing number"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Edit(DrivetrainText(), "\"axis\": [0, 1, 0]", "\"axis\": [0, 0, 0]")).find("zero vector"),
            std::string::npos);
}

TEST(TemplateJson, ImpossibleConnectionAndDuplicateId) {
  std::string e = ErrorOf(Edit(DrivetrainText(), "{\"type\": \"TOUCH\", \"a\": \"pinion\", \"b\": \"gear_a\"}",
                               "{\"type\": \"TOUCH\", \"a\": \"pinion\", \"b\": \"motor_drive\"}"));
  EXPECT_NE(e.find("a TOUCH connection between 'spur_gear' and 'motor' is not possible"), std::string::npos) << e;
  std::string d = ErrorOf(Edit(DrivetrainText(), "\"id\": \"wheel_rr\"", "\"id\": \"wheel_rl\""));
  EXPECT_NE(d.find("duplicate id 'wheel_rl'"), std::string::npos) << d;
}

// The template's fabrication is held to the ranges the editor's panel and a session file are
// (model's CheckFabrication): a 12 mm gap or a module of 0 is refused with its path and value.
TEST(TemplateJson, FabricationOutOfItsRangeNamesItsPathAndValue) {
  std::string gap = ErrorOf(Edit(DrivetrainText(), "\"min_gap\": 0.4", "\"min_gap\": 12"));
  EXPECT_NE(gap.find("fabrication.min_gap"), std::string::npos) << gap;
  EXPECT_NE(gap.find("minimal gap d_gap must be between 0 and 10 mm, not 12"), std::string::npos) << gap;
  std::string module = ErrorOf(Edit(DrivetrainText(), "\"gear_module\": 1.0", "\"gear_module\": 0"));
  EXPECT_NE(module.find("fabrication.gear_module"), std::string::npos) << module;
  EXPECT_NE(module.find("must be above 0"), std::string::npos) << module;
  std::string teeth = ErrorOf(Edit(DrivetrainText(), "\"min_teeth\": 10", "\"min_teeth\": 2"));
  EXPECT_NE(teeth.find("fabrication.min_teeth"), std::string::npos) << teeth;
  std::string shell = ErrorOf(Edit(DrivetrainText(), "\"shell_thickness\": 1.2", "\"shell_thickness\": -1"));
  EXPECT_NE(shell.find("shell thickness d_O must be between 0 and 20 mm, not -1"), std::string::npos) << shell;
}

TEST(TemplateJson, ValueOutsideItsBoundsAndUnknownParameter) {
  EXPECT_NE(ErrorOf(Edit(DrivetrainText(), "\"radius\": 1.5, \"length\": 80,", "\"radius\": 1.5, \"length\": 200,"))
                .find("outside its bounds"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Edit(DrivetrainText(), "\"radius\": 20, \"thickness\": 10,", "\"radius\": 20, \"thickness\": 10, \"teeth\": 3,"))
                .find("a wheel has no parameter 'teeth'"),
            std::string::npos);
}


// `proportional` (FORMAT.md, "functional"): each listed scalar of each part keeps its template
// ratio; a member fixed by its bounds, one without any listed scalar or one listed twice names
// its path.
TEST(TemplateJson, ProportionalSpecKeepsTheTemplateValuesAndNamesABadMember) {
  auto four_bar = ReadTextFile(std::string(COGFORM_SOURCE_DIR) + "/tests/data/four_bar.json");
  ASSERT_TRUE(four_bar.ok());
  // Free the linkage's sizes so that it may scale.
  nlohmann::json base = nlohmann::json::parse(*four_bar);
  for (auto& c : base["components"]) {
    if (c["id"] == "disk") c["bounds"]["crank_radius"] = {5, 20};
    if (c["id"] == "coupler") c["bounds"]["length"] = {20, 90};
    if (c["id"] == "rocker") c["bounds"]["length"] = {15, 60};
  }
  auto with = [&](const std::string& spec) {
    nlohmann::json j = base;
    j["functional"] = nlohmann::json::array({nlohmann::json::parse(spec)});
    return j.dump(1);
  };
  auto t = ParseTemplate(with("{\"type\": \"proportional\", \"parts\": [\"disk\", \"coupler\", \"rocker\"], "
                              "\"scalars\": [\"crank_radius\", \"length\"]}"),
                         "four_bar.json");
  ASSERT_TRUE(t.ok()) << t.error().message;
  ASSERT_EQ(t->functionals.size(), 1u);
  const FunctionalSpec& f = t->functionals[0];
  EXPECT_EQ(f.type, FunctionalType::kProportional);
  ASSERT_EQ(f.parts.size(), 3u);
  EXPECT_EQ(f.slots, (std::vector<int>{slot::kCrankRadius, slot::kBarLength, slot::kBarLength}));
  EXPECT_EQ(f.values, (std::vector<double>{10, 45, 30}));
  std::string fixed = ErrorOf(with("{\"type\": \"proportional\", \"parts\": [\"disk\", \"crank_pin\"], "
                                   "\"scalars\": [\"crank_radius\", \"radius\"]}"));
  EXPECT_NE(fixed.find("functional[0].parts[0]: 'disk''s radius is fixed by its bounds"), std::string::npos) << fixed;
  std::string none = ErrorOf(with("{\"type\": \"proportional\", \"parts\": [\"disk\", \"coupler\"], "
                                  "\"scalars\": [\"crank_radius\"]}"));
  EXPECT_NE(none.find("functional[0].parts[1]: 'coupler' (bar) has none of the listed scalars"), std::string::npos) << none;
  std::string twice = ErrorOf(with("{\"type\": \"proportional\", \"parts\": [\"coupler\", \"coupler\"], "
                                   "\"scalars\": [\"length\"]}"));
  EXPECT_NE(twice.find("functional[0].parts[1]: 'coupler' is listed twice"), std::string::npos) << twice;
  // The ground link: the pivot pin's distance from the crank axle's axis (40 mm in the template).
  auto linked = ParseTemplate(with("{\"type\": \"proportional\", \"parts\": [\"disk\", \"coupler\"], "
                                   "\"scalars\": [\"crank_radius\", \"length\"], \"axis_distances\": [[\"crank_axle\", \"pivot_pin\"]]}"),
                              "four_bar.json");
  ASSERT_TRUE(linked.ok()) << linked.error().message;
  ASSERT_EQ(linked->functionals[0].axis_pairs.size(), 1u);
  EXPECT_NEAR(linked->functionals[0].axis_values[0], 40, 1e-9);
  std::string on_axis = ErrorOf(with("{\"type\": \"proportional\", \"parts\": [\"disk\", \"coupler\"], "
                                     "\"scalars\": [\"crank_radius\", \"length\"], \"axis_distances\": [[\"crank_axle\", \"disk\"]]}"));
  EXPECT_NE(on_axis.find("functional[0].axis_distances[0]: 'disk' lies on 'crank_axle''s axis"), std::string::npos) << on_axis;
  std::string one = ErrorOf(with("{\"type\": \"proportional\", \"parts\": [\"coupler\"], \"scalars\": [\"length\"]}"));
  EXPECT_NE(one.find("functional[0].parts: expected an array of at least two component ids"), std::string::npos) << one;
}
}  // namespace
}  // namespace cogform

namespace cogform {
namespace {

TEST(TemplateJson, DriverRangeIsReadAndABadOneNamesItsPath) {
  auto t = ParseTemplate(DrivetrainText(), "drivetrain.json");
  ASSERT_TRUE(t.ok()) << t.error().message;
  const Driver& steer = t->drivers.back();
  EXPECT_EQ(steer.role, "steer");
  EXPECT_EQ(steer.range_lo_deg, -25);
  EXPECT_EQ(steer.range_hi_deg, 25);
  std::string bad = Edit(DrivetrainText(), "\"range_deg\": [-25, 25]", "\"range_deg\": [25, -25]");
  EXPECT_NE(ErrorOf(bad).find("drivers[1].range_deg"), std::string::npos) << ErrorOf(bad);
}

}  // namespace
}  // namespace cogform

namespace cogform {
namespace {

TEST(TemplateJson, ParallelPinsAreReadAndAWrongPairNamesItsPath) {
  std::ifstream in(std::string(COGFORM_SOURCE_DIR) + "/templates/windup.json");
  std::stringstream ss;
  ss << in.rdbuf();
  auto t = ParseTemplate(ss.str(), "windup.json");
  ASSERT_TRUE(t.ok()) << t.error().message;
  int parallel = 0;
  for (const auto& c : t->connections) parallel += c.type == ConnectionType::kParallel;
  EXPECT_EQ(parallel, 6);  // knee, elbow and shoulder to the crank pin, per side
  ASSERT_EQ(t->functionals.size(), 2u);  // the walker's proportions: its sizes, and the shins' widths
  for (const auto& f : t->functionals) EXPECT_EQ(f.type, FunctionalType::kProportional);
  std::string e = ErrorOf(Edit(ss.str(), "\"type\": \"PARALLEL\",\n   \"a\": \"knee_l\"",
                               "\"type\": \"PARALLEL\",\n   \"a\": \"thigh_front_l\""));
  EXPECT_NE(e.find("a PARALLEL connection between 'bar' and 'pin' is not possible"), std::string::npos) << e;
  EXPECT_NE(e.find("connections["), std::string::npos) << e;
}

TEST(TemplateJson, EqualScalarSpecIsReadAndABadScalarNamesItsPath) {
  std::string spec = "{\"type\": \"parallel\", \"a\": \"axle_rear\", \"b\": \"axle_fl\"},";
  auto t = ParseTemplate(
      Edit(DrivetrainText(), spec, spec + " {\"type\": \"equal\", \"a\": \"wheel_fl\", \"b\": \"wheel_rl\", \"scalar\": \"radius\"},"),
      "t.json");
  ASSERT_TRUE(t.ok()) << t.error().message;
  const FunctionalSpec& f = t->functionals[1];
  EXPECT_EQ(f.type, FunctionalType::kEqualScalar);
  EXPECT_EQ(f.slot, slot::kRadius);
  EXPECT_EQ(t->components[f.parts[0]].id, "wheel_fl");
  std::string e = ErrorOf(
      Edit(DrivetrainText(), spec, spec + " {\"type\": \"equal\", \"a\": \"wheel_fl\", \"b\": \"wheel_rl\", \"scalar\": \"teeth\"},"));
  EXPECT_NE(e.find("functional[1].scalar: 'wheel_fl' (wheel) has no scalar 'teeth'"), std::string::npos) << e;
  std::string m = ErrorOf(
      Edit(DrivetrainText(), spec, spec + " {\"type\": \"equal\", \"a\": \"wheel_fl\", \"b\": \"axle_rear\", \"scalar\": \"thickness\"},"));
  EXPECT_NE(m.find("functional[1].scalar: 'axle_rear' (axle) has no scalar 'thickness'"), std::string::npos) << m;
}

}  // namespace
}  // namespace cogform

namespace cogform {
namespace {

// Bounds given as shares of the shape (FORMAT.md, "components"): read as shares, sized by the
// shape the session places, and a share that is not one names its path.
TEST(TemplateJson, BoundsGivenAsSharesOfTheShapeAreSizedByTheShape) {
  const std::string wheel = "\"bounds\": {\"radius\": [12, {\"max\": [32, \"45% height\"]}]";
  auto t = ParseTemplate(DrivetrainText(), "drivetrain.json");
  ASSERT_TRUE(t.ok()) << t.error().message;
  int rl = t->IndexOf("wheel_rl");
  ASSERT_TRUE(t->components[rl].bounds[slot::kRadius].is_relative());
  EXPECT_FALSE(t->components[rl].bounds[slot::kRadius].is_fixed());
  // A tall shape lifts the cap, a low one keeps the 32 mm floor of the larger-of.
  MechanismTemplate tall = *t, low = *t;
  ASSERT_TRUE(ResolveShapeBounds(&tall, Eigen::Vector3d(200, 90, 120)).ok());
  EXPECT_DOUBLE_EQ(tall.components[rl].bounds[slot::kRadius].hi, 54);
  EXPECT_DOUBLE_EQ(tall.components[rl].bounds[slot::kRadius].lo, 12);
  EXPECT_FALSE(tall.components[rl].bounds[slot::kRadius].is_relative());
  ASSERT_TRUE(ResolveShapeBounds(&low, Eigen::Vector3d(200, 90, 40)).ok());
  EXPECT_DOUBLE_EQ(low.components[rl].bounds[slot::kRadius].hi, 32);

  // A share alone, of each extent; the value is brought within the resolved bounds.
  auto alone = ParseTemplate(Edit(DrivetrainText(), wheel, "\"bounds\": {\"radius\": [\"5% width\", \"10%length\"]"), "t.json");
  ASSERT_TRUE(alone.ok()) << alone.error().message;
  ASSERT_TRUE(ResolveShapeBounds(&*alone, Eigen::Vector3d(150, 100, 50)).ok());
  EXPECT_DOUBLE_EQ(alone->components[rl].bounds[slot::kRadius].lo, 5);
  EXPECT_DOUBLE_EQ(alone->components[rl].bounds[slot::kRadius].hi, 15);
  EXPECT_DOUBLE_EQ(alone->components[rl].scalars[slot::kRadius], 15);  // 20 clamped
  // A shape so small that the share falls below the other end is refused with the bound's path.
  std::string small;
  {
    auto smaller = ParseTemplate(Edit(DrivetrainText(), wheel, "\"bounds\": {\"radius\": [12, \"45% height\"]"), "t.json");
    ASSERT_TRUE(smaller.ok()) << smaller.error().message;
    auto s = ResolveShapeBounds(&*smaller, Eigen::Vector3d(100, 50, 20));
    ASSERT_FALSE(s.ok());
    small = s.error().message;
  }
  EXPECT_NE(small.find("components[2].bounds.radius"), std::string::npos) << small;
  EXPECT_NE(small.find("[12.00, 9.00]"), std::string::npos) << small;

  for (const char* bad : {"\"45% depth\"", "\"45 height\"", "\"-5% height\"", "{\"max\": [32]}",
                          "{\"max\": [\"45% height\", \"10% width\"]}", "{\"most\": [32, \"45% height\"]}", "null"}) {
    std::string e = ErrorOf(Edit(DrivetrainText(), wheel, std::string("\"bounds\": {\"radius\": [12, ") + bad + "]"));
    EXPECT_NE(e.find("components[2].bounds.radius[1]"), std::string::npos) << bad << ": " << e;
  }
}

}  // namespace
}  // namespace cogform

namespace cogform {
namespace {

// Every unconnected pair gets a collision term: a template of 10000 parts (50M pairs) is refused
// at once instead of filling the memory.
TEST(TemplateJson, TooManyComponentsAreRefusedWithTheCount) {
  std::string text = R"({"name": "MANY", "components": [)";
  for (int i = 0; i < 20001; ++i)
    text += std::string(i ? ", " : "") + R"({"id": "a)" + std::to_string(i) +
            R"(", "type": "axle", "position": [0, 0, 0], "axis": [0, 0, 1], "radius": 1, "length": 5})";
  text += R"(], "connections": [], "functional": [], "drivers": []})";
  std::string e = ErrorOf(text);
  EXPECT_NE(e.find("components: has 20001 components; a template may have at most 20000"), std::string::npos) << e;
}

}  // namespace
}  // namespace cogform
