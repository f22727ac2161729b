// A large mechanism's drag step solves the parts near the dragged one and holds the rest
// (SolverOptions::local_drag_min_parts, issue 15): what it keeps must pass the whole mechanism's
// check, the parts it holds must not move, and a drag the near parts cannot follow is solved whole.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <string>

#include "io/edit_script.h"
#include "io/mesh_io.h"
#include "session/session.h"
#include "solver/part_graph.h"
#include "support/grid_cache.h"
#include "support/scratch.h"
#include "support/shapes.h"

namespace cogform {
namespace {

ConstraintTerm Reading(std::vector<int> parts) {
  ConstraintTerm t;
  for (int p : parts) t.blocks.push_back({p, Block::kPosition});
  return t;
}

TEST(PartGraph, PartsWithinHopsInOrderOfDistanceAndNotPastAHeldPart) {
  // 0-1-2-3 in a row; one term reads 1, 4 and 5 together; 4 is not passed through, 6 hangs on it.
  const std::vector<ConstraintTerm> terms = {Reading({0, 1}), Reading({1, 2}), Reading({2, 3}), Reading({1, 4, 5}),
                                             Reading({4, 6})};
  const PartGraph g(7, terms, {1, 1, 1, 1, 0, 1, 1});
  EXPECT_EQ(g.Within(0, 0), (std::vector<int>{0}));
  EXPECT_EQ(g.Within(0, 1), (std::vector<int>{0, 1}));
  EXPECT_EQ(g.Within(0, 2), (std::vector<int>{0, 1, 2, 4, 5}));
  EXPECT_EQ(g.Within(0, 9), (std::vector<int>{0, 1, 2, 4, 5, 3}));  // never 6: only 4 leads there
  EXPECT_EQ(g.Within(4, 1), (std::vector<int>{4, 1, 5, 6}));        // a held part is left from, not passed
  EXPECT_EQ(g.TermsOf(1), (std::vector<int>{0, 1, 3}));
  EXPECT_TRUE(g.Within(7, 2).empty());
}

// A motor on the first of `axles` axles in a row along x, 10 mm apart, each with a spur gear that
// meshes with the next (as tools/make_gear_train.py makes them), in a box with 12 mm of room.
std::string GearRow(int axles, const char* pitch_radius_bounds) {
  std::string c = R"({"id": "motor", "type": "motor", "position": [0, 12, 30], "axis": [0, -1, 0], "inside": true,
     "radius": 6, "length": 14, "bounds": {"radius": [6, 6], "length": [14, 14]}})";
  std::string k = R"({"type": "FIX", "a": "motor", "b": "axle_0"})";
  for (int i = 0; i < axles; ++i) {
    const std::string n = std::to_string(i), x = std::to_string(10 * i);
    c += R"(, {"id": "axle_)" + n + R"(", "type": "axle", "position": [)" + x + R"(, 0, 30], "axis": [0, 1, 0],
       "inside": true, "radius": 1.5, "length": 30, "bounds": {"radius": [1.5, 1.5], "length": [10, 45]}})";
    c += R"(, {"id": "gear_)" + n + R"(", "type": "spur_gear", "position": [)" + x + R"(, -2, 30], "axis": [0, 1, 0],
       "inside": true, "pitch_radius": 5, "thickness": 4, "teeth": 10, "module": 1,
       "bounds": {"pitch_radius": )" + pitch_radius_bounds + R"(, "thickness": [4, 4], "teeth": [8, 40], "module": [1, 1]}})";
    k += R"(, {"type": "FIX", "a": "gear_)" + n + R"(", "b": "axle_)" + n + R"("})";
    if (i > 0) k += R"(, {"type": "TOUCH", "a": "gear_)" + std::to_string(i - 1) + R"(", "b": "gear_)" + n + R"("})";
  }
  return R"({"name": "GEAR-ROW", "fabrication": {"shell_thickness": 1.2, "min_gap": 0.4, "min_teeth": 8, "gear_module": 1.0},
    "components": [)" + c + R"(], "connections": [)" + k + R"(], "functional": [], "drivers": [{"component": "motor", "role": "drive"}]})";
}

std::unique_ptr<Session> OpenRow(int axles, const char* bounds, int local_from) {
  const std::string name = "gear_row_" + std::to_string(axles) + (bounds[1] == '5' ? "_rigid" : "");
  const std::string tpath = testing::ScratchPath(name + ".json"), mpath = testing::ScratchPath(name + ".obj");
  std::ofstream(tpath) << GearRow(axles, bounds);
  EXPECT_TRUE(WriteObj(testing::MakeBox({-20, -28, 6}, {10.0 * (axles - 1) + 20, 28, 54}), mpath).ok());
  SessionOptions o = testing::WithSharedGridCache();
  o.solver.local_drag_min_parts = local_from;
  auto s = Session::Open(tpath, mpath, o);
  EXPECT_TRUE(s.ok()) << s.error().message;
  return s.ok() ? std::move(*s) : nullptr;
}

bool SamePart(const ComponentState& a, const ComponentState& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(LocalDrag, AGearRowDraggedAtOneEndMovesOnlyTheGearsNearItAndIsValidEverywhere) {
  const int axles = 40;  // 81 parts
  auto local = OpenRow(axles, "[4, 20]", 50);
  auto whole = OpenRow(axles, "[4, 20]", 0);
  ASSERT_TRUE(local && whole);
  const MechanismTemplate& t = local->mechanism();
  const int n = static_cast<int>(t.components.size());
  const double tol = local->solver().options().hard_tolerance_mm;
  for (const char* dragged : {"axle_39", "axle_20"}) {
    const int k = t.IndexOf(dragged);
    for (Session* s : {local.get(), whole.get()}) {
      const bool is_local = s == local.get();
      const Eigen::Vector3d from = s->design().position(k);
      for (int step = 1; step <= 6; ++step) {
        const Design before = s->design();
        StepReport r = s->DragStep(k, from + Eigen::Vector3d(0, 0, 0.5 * step));
        ASSERT_TRUE(r.accepted()) << dragged << " step " << step << ": " << r.message;
        EXPECT_LE(r.max_hard_residual, tol);
        // The whole mechanism's check, every term and every pair within reach, not the step's own.
        EXPECT_LE(s->solver().MaxHardResidualAt(s->design()), tol) << dragged << " step " << step;
        EXPECT_TRUE(s->VerifyContainment().is_ok) << dragged << " step " << step;
        EXPECT_NEAR((s->design().position(k) - from).z(), 0.5 * step, 1e-9);
        int moved = 0;
        for (int i = 0; i < n; ++i) moved += !SamePart(before.parts[i], s->design().parts[i]);
        if (is_local) {
          EXPECT_LT(r.parts_solved, n / 2) << dragged << " step " << step;
          EXPECT_LE(moved, r.parts_solved);
          EXPECT_GT(moved, 1);  // the dragged axle's gear and its neighbours follow
        } else {
          EXPECT_EQ(r.parts_solved, n);
        }
      }
      // The far end of the row holds still in the local solve: 20 axles from either drag.
      StepReport released = s->Release(k);
      ASSERT_TRUE(released.accepted()) << released.message;
      EXPECT_LE(s->solver().MaxHardResidualAt(s->design()), tol);
    }
  }
  EXPECT_GT(local->design().position(t.IndexOf("axle_39")).z(), 30 + 2.5);
  EXPECT_GT(whole->design().position(t.IndexOf("axle_39")).z(), 30 + 2.5);
}

TEST(LocalDrag, ADragTheNearPartsCannotFollowIsSolvedWhole) {
  // Every gear's radius is fixed: the row is a rigid bar at full stretch, and pulling its end
  // along the row moves every part, the motor at the far end too.
  auto s = OpenRow(30, "[5, 5]", 50);
  ASSERT_TRUE(s);
  const MechanismTemplate& t = s->mechanism();
  const int n = static_cast<int>(t.components.size());
  const int end = t.IndexOf("axle_29"), motor = t.IndexOf("motor");
  const Eigen::Vector3d from = s->design().position(end), motor_from = s->design().position(motor);
  StepReport r = s->DragStep(end, from + Eigen::Vector3d(0.5, 0, 0));
  ASSERT_TRUE(r.accepted()) << r.message;
  EXPECT_EQ(r.parts_solved, n);
  EXPECT_GT((s->design().position(motor) - motor_from).x(), 0.45);  // the row may bend a little, no more
  EXPECT_LE(s->solver().MaxHardResidualAt(s->design()), s->solver().options().hard_tolerance_mm);
  // The next step tries the near parts first again (a row that bent may straighten near its end),
  // and starts from the last step's motion continued: by the parts it frees alone.
  const Design before = s->design();
  StepReport again = s->DragStep(end, from + Eigen::Vector3d(1, 0, 0));
  ASSERT_TRUE(again.accepted()) << again.message;
  int moved = 0;
  for (int i = 0; i < n; ++i) moved += !SamePart(before.parts[i], s->design().parts[i]);
  EXPECT_LE(moved, again.parts_solved);
  EXPECT_LE(s->solver().MaxHardResidualAt(s->design()), s->solver().options().hard_tolerance_mm);
  EXPECT_TRUE(s->VerifyContainment().is_ok);
}

// Every shipped template's documented drags, each step solved on the parts one hard term from the
// dragged one (and those touching them): the smallest scope, so the most is held still. Contacts
// with the ground, parts that touch, containment and the whole fallback all take part.
TEST(LocalDrag, TheShippedScriptsSolvedNearTheDraggedPartKeepOnlyValidStates) {
  struct Case {
    const char *tmpl, *shape, *edits;
  };
  for (const Case& c : {Case{"drivetrain", "assets/car.obj", "drivetrain_car"},
                        Case{"gear_train", "assets/gearbox.obj", "gear_train_gearbox"}}) {
    const std::string root = std::string(COGFORM_SOURCE_DIR) + "/";
    SessionOptions o = testing::WithSharedGridCache();
    o.solver.local_drag_min_parts = 1;
    o.solver.local_drag_hops = 1;
    auto s = Session::Open(root + "templates/" + c.tmpl + ".json", root + c.shape, o);
    ASSERT_TRUE(s.ok()) << s.error().message;
    auto edits = LoadEditScript(root + "templates/edits/" + c.edits + ".json", (*s)->mechanism());
    ASSERT_TRUE(edits.ok()) << edits.error().message;
    const int n = static_cast<int>((*s)->mechanism().components.size());
    const double tol = (*s)->solver().options().hard_tolerance_mm;
    int near_steps = 0, accepted = 0;
    for (const Edit& e : *edits) {
      if (e.kind != Edit::Kind::kDrag) {
        ASSERT_TRUE((*s)->Apply(e).ok()) << c.edits;
        continue;
      }
      const Eigen::Vector3d start = (*s)->design().position(e.component);
      for (size_t k = 0; k < e.path.size(); ++k) {
        const Design before = (*s)->design();
        StepReport r = (*s)->DragStep(e.component, e.Target(k, start));
        int moved = 0;
        for (int i = 0; i < n; ++i) moved += !SamePart(before.parts[i], (*s)->design().parts[i]);
        if (!r.accepted()) {
          EXPECT_EQ(moved, 0) << c.edits << ": a refused step moved parts";
          continue;
        }
        ++accepted;
        near_steps += r.parts_solved < n;
        EXPECT_LE(moved, r.parts_solved) << c.edits;
        EXPECT_LE(r.max_hard_residual, tol) << c.edits;
        EXPECT_LE((*s)->solver().MaxHardResidualAt((*s)->design()), tol) << c.edits << ", " << r.parts_solved << " parts solved";
      }
      if (e.release) ASSERT_TRUE((*s)->Release(e.component).accepted()) << c.edits;
    }
    EXPECT_GT(accepted, 10) << c.edits;
    EXPECT_GE(near_steps, accepted / 4) << c.edits << ": the scope was hardly used, so it was hardly tested";
    EXPECT_LE((*s)->solver().MaxHardResidualAt((*s)->design()), tol) << c.edits;
  }
}

}  // namespace
}  // namespace cogform
