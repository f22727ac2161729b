// Containment per part in the solver: the slider-crank's hand belongs to a part of the shape cut
// off at x = 92 (the arm), while the guide, inside, belongs to the body. A full solve slides the
// mechanism until the hand is inside its part and the guide is still out of it.
#include <gtest/gtest.h>

#include "constraints/expand_template.h"
#include "io/template_json.h"
#include "solver/mechanism_solver.h"

namespace cogform {
namespace {

struct SliderCrankWithArm : public ::testing::Test {
  void SetUp() override {
    auto loaded = LoadTemplate(std::string(COGFORM_SOURCE_DIR) + "/tests/data/slider_crank.json");
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    t = *loaded;
    t.components[t.IndexOf("guide")].is_inside = true;
    ShapePart arm;
    arm.name = "arm";
    arm.handles = {t.IndexOf("hand")};
    arm.planes = {CutPlane{Eigen::Vector3d(92, 0, 0), Eigen::Vector3d(1, 0, 0)}};
    seg.parts = {arm};
  }
  MechanismTemplate t;
  ShapeSegmentation seg;
};

TEST_F(SliderCrankWithArm, TermsNameThePartAndTheSideEachComponentKeepsTo) {
  auto terms = MakePartContainmentTerms(t, Design::FromTemplate(t), seg, nullptr, 0.15, 100);
  ASSERT_EQ(terms.size(), 2u);  // the hand inside the arm, the guide out of it; the rest is not inside
  EXPECT_EQ(terms[0].name, "guide out of part arm");
  EXPECT_EQ(terms[1].name, "hand inside part arm (cut 1)");
  for (const auto& term : terms) EXPECT_FALSE(term.is_hard);
}

// Given by face labels, the arm is held to the plane of its border the same way.
TEST_F(SliderCrankWithArm, ALabelledPartIsHeldToItsBorderPlane) {
  seg.parts[0].border_plane = seg.parts[0].planes[0];
  seg.parts[0].planes.clear();
  auto terms = MakePartContainmentTerms(t, Design::FromTemplate(t), seg, nullptr, 0.15, 100);
  ASSERT_EQ(terms.size(), 2u);
  EXPECT_EQ(terms[0].name, "guide out of part arm");
  EXPECT_EQ(terms[1].name, "hand inside part arm (its border)");
  auto solver = MechanismSolver::Create(t, Design::FromTemplate(t), nullptr, SolverOptions{}, &seg);
  ASSERT_TRUE(solver.ok()) << solver.error().message;
  ASSERT_TRUE((*solver)->SolveFully().accepted());
  EXPECT_GE((*solver)->design().position(t.IndexOf("hand")).x(), 92 + 2.5 * 0.5);
  seg.parts[0].border_plane.reset();  // a border far from one plane: checked only
  EXPECT_TRUE(MakePartContainmentTerms(t, Design::FromTemplate(t), seg, nullptr, 0.15, 100).empty());
}

TEST_F(SliderCrankWithArm, AFullSolveMovesTheHandIntoItsPart) {
  auto solver = MechanismSolver::Create(t, Design::FromTemplate(t), nullptr, SolverOptions{}, &seg);
  ASSERT_TRUE(solver.ok()) << solver.error().message;
  MechanismSolver& s = **solver;
  ASSERT_GT(s.ContainmentEnergy(), 0) << "the hand starts 2 mm short of its part";
  StepReport r = s.SolveFully();
  ASSERT_TRUE(r.accepted()) << r.message;
  EXPECT_LE(s.MaxHardResidual(), 1e-6);
  EXPECT_LT(s.ContainmentEnergy(), 1e-8);
  EXPECT_GE(s.design().position(t.IndexOf("hand")).x(), 92 + 2.5 * 0.5);  // past the cut with its half length
  EXPECT_LT(s.design().position(t.IndexOf("guide")).x(), 92);

  // Without the segmentation nothing pulls the hand there.
  auto plain = MechanismSolver::Create(t, Design::FromTemplate(t), nullptr, SolverOptions{});
  ASSERT_TRUE(plain.ok());
  EXPECT_EQ((*plain)->ContainmentEnergy(), 0);
}

}  // namespace
}  // namespace cogform
