// The expansion of connections into constraints, and the connection rules.
#include "constraints/expand_template.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "io/template_json.h"

namespace cogform {
namespace {

MechanismTemplate Load(const std::string& name) {
  auto t = LoadTemplate(std::string(COGFORM_SOURCE_DIR) + "/templates/" + name);
  EXPECT_TRUE(t.ok()) << (t.ok() ? "" : t.error().message);
  return *t;
}

TEST(ExpandTemplate, DrivetrainTermsHoldAtTheTemplatesOwnState) {
  MechanismTemplate t = Load("drivetrain.json");
  auto terms = ExpandHardConstraints(t);
  ASSERT_TRUE(terms.ok()) << terms.error().message;
  Design d = Design::FromTemplate(t);
  int functional = 0;
  for (const auto& term : *terms) {
    functional += term.category == ConstraintCategory::kFunctional;
    std::vector<const double*> blocks;
    for (const auto& b : term.blocks) {
      const auto& p = d.parts[b.component];
      blocks.push_back(b.block == Block::kPosition ? p.x : b.block == Block::kAxis ? p.d : p.s);
    }
    std::vector<double> r(term.check->num_residuals());
    ASSERT_TRUE(term.check->Evaluate(blocks.data(), r.data(), nullptr));
    for (double v : r) EXPECT_LT(std::abs(v), 1e-4) << term.name;  // the file rounds to 4 digits
  }
  EXPECT_EQ(functional, 7);
}

TEST(ExpandTemplate, GearTrainFromMotorToWheel) {
  MechanismTemplate t = Load("drivetrain.json");
  auto train = FindGearTrain(t, t.IndexOf("motor_drive"), t.IndexOf("wheel_rl"));
  ASSERT_TRUE(train.ok()) << train.error().message;
  ASSERT_EQ(train->size(), 2u);
  EXPECT_EQ((*train)[0], std::make_pair(t.IndexOf("pinion"), t.IndexOf("gear_a")));
  EXPECT_EQ((*train)[1], std::make_pair(t.IndexOf("gear_b"), t.IndexOf("gear_rear")));
  EXPECT_FALSE(FindGearTrain(t, t.IndexOf("motor_drive"), t.IndexOf("wheel_fl")).ok());
}

TEST(ExpandTemplate, UnconnectedPairsExcludeConnectedOnes) {
  MechanismTemplate t = Load("gear_train.json");
  auto pairs = UnconnectedPairs(t);
  int n = static_cast<int>(t.components.size());
  EXPECT_EQ(pairs.size(), static_cast<size_t>(n * (n - 1) / 2 - 7));
}

// A linkage's pins kept parallel: a mechanical term that holds at the template's own pose, and
// the two pins, which do not touch, are still kept apart.
TEST(ExpandTemplate, ParallelPinsAreMechanicalAndStillCollisionChecked) {
  MechanismTemplate t = Load("tapping.json");
  auto terms = ExpandHardConstraints(t);
  ASSERT_TRUE(terms.ok()) << terms.error().message;
  Design d = Design::FromTemplate(t);
  int joint = t.IndexOf("joint_thumb"), crank = t.IndexOf("crank_pin_thumb"), parallel = 0, functional = 0;
  for (const auto& term : *terms) {
    if (term.category == ConstraintCategory::kFunctional) {  // the proportions: met at the template's sizes
      ++functional;
      EXPECT_TRUE(term.functor == "scalar_ratio" || term.functor == "axis_distance_ratio") << term.name;
      std::vector<const double*> blocks;
      for (const BlockRef& b : term.blocks)
        blocks.push_back(b.block == Block::kPosition ? d.parts[b.component].x
                         : b.block == Block::kAxis   ? d.parts[b.component].d
                                                     : d.parts[b.component].s);
      std::vector<double> r(term.check->num_residuals());
      ASSERT_TRUE(term.check->Evaluate(blocks.data(), r.data(), nullptr));
      for (double v : r) EXPECT_LT(std::abs(v), 1e-9) << term.name;
    }
    if (term.name.rfind("PARALLEL ", 0) != 0) continue;
    EXPECT_EQ(term.functor, "parallel_axes");
    EXPECT_EQ(term.category, ConstraintCategory::kMechanical) << term.name;
    ++parallel;
    if (term.components != std::vector<int>{joint, crank}) continue;
    const double* blocks[2] = {d.parts[joint].d, d.parts[crank].d};
    std::vector<double> r(term.check->num_residuals());
    ASSERT_TRUE(term.check->Evaluate(blocks, r.data(), nullptr));
    for (double v : r) EXPECT_LT(std::abs(v), 1e-8) << term.name;
  }
  EXPECT_EQ(parallel, 10);  // joint and knuckle of five fingers
  ASSERT_EQ(t.functionals.size(), 1u);  // one group: each member but the first against the first
  EXPECT_EQ(functional, static_cast<int>(t.functionals[0].parts.size() - 1 + t.functionals[0].axis_pairs.size()));
  EXPECT_EQ(t.functionals[0].axis_pairs.size(), 5u);  // each finger's ground link: crank shaft to knuckle
  auto pairs = UnconnectedPairs(t);
  EXPECT_NE(std::find(pairs.begin(), pairs.end(), std::make_pair(std::min(joint, crank), std::max(joint, crank))),
            pairs.end());
}


}  // namespace
}  // namespace cogform
