#include "io/edit_script.h"

#include <gtest/gtest.h>

#include "io/template_json.h"

namespace cogform {
namespace {

MechanismTemplate Drivetrain() {
  auto t = LoadTemplate(std::string(COGFORM_SOURCE_DIR) + "/templates/drivetrain.json");
  EXPECT_TRUE(t.ok());
  return *t;
}

TEST(EditScript, DragWithSubdividedPath) {
  auto e = ParseEditScript(R"({"edits": [{"drag": "wheel_rr", "to": [[0, 0, 0], [6, 0, 0]], "steps": 3},
                                         {"remove_user_constraint": "wheel_rr"},
                                         {"set": {"component": "gear_a", "param": "teeth", "value": 22}}]})",
                           "e.json", Drivetrain());
  ASSERT_TRUE(e.ok()) << e.error().message;
  ASSERT_EQ(e->size(), 3u);
  ASSERT_EQ((*e)[0].path.size(), 4u);
  EXPECT_NEAR((*e)[0].path[1].x(), 2, 1e-12);
  EXPECT_TRUE((*e)[0].release);
  EXPECT_EQ((*e)[2].slot, 2);
}

TEST(EditScript, ADragByOffsetsStartsWhereThePartIs) {
  auto e = ParseEditScript(R"({"edits": [{"drag": "wheel_rr", "by": [0, 0, 5], "steps": 10},
                                         {"drag": "gear_a", "by": [[1, 0, 0], [1, 2, 0]]}]})",
                           "e.json", Drivetrain());
  ASSERT_TRUE(e.ok()) << e.error().message;
  const Edit& lift = (*e)[0];
  EXPECT_TRUE(lift.relative);
  ASSERT_EQ(lift.path.size(), 10u);  // the start itself is no step
  const Eigen::Vector3d start(40, -20, 7);
  for (size_t k = 0; k < lift.path.size(); ++k)
    EXPECT_NEAR((lift.Target(k, start) - (start + Eigen::Vector3d(0, 0, 0.5 * (k + 1)))).norm(), 0, 1e-12) << k;
  const Edit& corner = (*e)[1];
  ASSERT_EQ(corner.path.size(), 2u);
  EXPECT_NEAR((corner.Target(1, start) - Eigen::Vector3d(41, -18, 7)).norm(), 0, 1e-12);
  auto both = ParseEditScript(R"({"edits": [{"drag": "wheel_rr", "to": [1, 2, 3], "by": [0, 0, 1]}]})", "e.json", Drivetrain());
  ASSERT_FALSE(both.ok());
  EXPECT_NE(both.error().message.find("e.json: edits[0]: a drag has either \"to\""), std::string::npos) << both.error().message;
  auto empty = ParseEditScript(R"({"edits": [{"drag": "wheel_rr", "by": []}]})", "e.json", Drivetrain());
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.error().message.find("edits[0].by: expected a list of [dx, dy, dz] offsets"), std::string::npos)
      << empty.error().message;
}

TEST(EditScript, AShapeStepEditsTheLoadedShapeAndABadOneNamesItsPath) {
  auto e = ParseEditScript(R"({"edits": [{"shape": {"scale": [1.1, 1, 1.2], "slabs": [{"axis": "x", "cut": 0, "amount": 10}]}},
                                         {"shape": {}}]})",
                           "e.json", Drivetrain());
  ASSERT_TRUE(e.ok()) << e.error().message;
  ASSERT_EQ(e->size(), 2u);
  const Edit& stretch = (*e)[0];
  EXPECT_EQ(stretch.kind, Edit::Kind::kShape);
  EXPECT_EQ(stretch.shape.scale, Eigen::Vector3d(1.1, 1, 1.2));
  ASSERT_EQ(stretch.shape.slabs.size(), 1u);
  EXPECT_EQ(stretch.shape.slabs[0].amount_mm, 10);
  EXPECT_TRUE((*e)[1].shape.is_identity());  // back to the shape as loaded
  auto bad = ParseEditScript(R"({"edits": [{"shape": {"scale": "large"}}]})", "e.json", Drivetrain());
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("e.json: edits[0].shape.scale"), std::string::npos) << bad.error().message;
}

TEST(EditScript, ErrorsNameThePath) {
  auto t = Drivetrain();
  auto unknown = ParseEditScript(R"({"edits": [{"drag": "wheel_xx", "to": [1, 2, 3]}]})", "e.json", t);
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find("e.json: edits[0].drag: the template has no component 'wheel_xx'"),
            std::string::npos)
      << unknown.error().message;
  auto param = ParseEditScript(R"({"edits": [{"set": {"component": "wheel_rr", "param": "teeth", "value": 3}}]})",
                               "e.json", t);
  ASSERT_FALSE(param.ok());
  EXPECT_NE(param.error().message.find("edits[0].set.param"), std::string::npos);
  auto shape = ParseEditScript(R"({"edits": {}})", "e.json", t);
  EXPECT_FALSE(shape.ok());
  auto bad = ParseEditScript(R"({"edits": [{"drag": "wheel_rr", "to": [[1, 2]]}]})", "e.json", t);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("edits[0].to[0]: expected 3 numbers"), std::string::npos) << bad.error().message;
}

// Counts from the input are bounded before anything is allocated: 2^31 steps (which used to wrap
// into a small count) and a subdivision into 2e6 targets are refused with their path.
TEST(EditScript, StepCountsAreBoundedBeforeAllocating) {
  auto t = Drivetrain();
  for (const char* steps : {"2147483648", "4294967297", "0", "-3", "2.5", "10001"}) {
    auto e = ParseEditScript(std::string(R"({"edits": [{"drag": "wheel_rr", "to": [[0, 0, 0], [6, 0, 0]], "steps": )") + steps + "}]}",
                             "e.json", t);
    ASSERT_FALSE(e.ok()) << steps;
    EXPECT_NE(e.error().message.find("edits[0].steps: expected a whole number of steps from 1 to 10000"), std::string::npos)
        << steps << ": " << e.error().message;
  }
  std::string many = R"({"edits": [{"drag": "wheel_rr", "to": [)";
  for (int i = 0; i < 200; ++i) many += std::string(i ? ", " : "") + "[" + std::to_string(i) + ", 0, 0]";
  many += R"(], "steps": 10000}]})";
  auto e = ParseEditScript(many, "e.json", t);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message.find("edits[0]: the drag would have 1990001 targets; at most 100000"), std::string::npos)
      << e.error().message;
  auto fine = ParseEditScript(R"({"edits": [{"drag": "wheel_rr", "to": [[0, 0, 0], [6, 0, 0]], "steps": 10000}]})", "e.json", t);
  ASSERT_TRUE(fine.ok()) << fine.error().message;
  EXPECT_EQ((*fine)[0].path.size(), 10001u);
}

}  // namespace
}  // namespace cogform
