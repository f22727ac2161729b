// The editor's solver worker without a window: pause and resume, newest-target-wins drags, undo
// and redo of shape and fabrication edits, and plain errors.
#include "gui/solver_worker.h"

#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <nlohmann/json.hpp>

#include "gui/open_worker.h"
#include "support/scratch.h"

namespace cogform::gui {
namespace {

class SolverWorkerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // A coarser field than the default: several tests build the fields of edited shapes.
    WorkerView v = OpenAndWait(worker, "templates/gear_train.json", "assets/gearbox.obj", 96);
    ASSERT_TRUE(v.has_session) << v.message;
    part = v.mechanism->IndexOf("axle_out");
    start = v.design.position(part);
  }
  void Drag(const std::vector<Eigen::Vector3d>& targets) {
    for (const auto& t : targets) {
      Command c{Command::Kind::kDragTo};
      c.component = part;
      c.target = t;
      worker.Post(c);
    }
    Command r{Command::Kind::kRelease};
    r.component = part;
    r.target = targets.back();
    worker.Post(r);
    worker.WaitIdle();
  }
  SolverWorker worker;
  int part = -1;
  Eigen::Vector3d start;
};

TEST_F(SolverWorkerTest, DragsEndAtTheLastTargetWithAValidState) {
  std::vector<Eigen::Vector3d> path;
  for (int i = 1; i <= 12; ++i) path.push_back(start + Eigen::Vector3d(0, 0, 0.5 * i));
  Drag(path);
  WorkerView v = worker.View();
  EXPECT_LT((v.design.position(part) - path.back()).norm(), 0.05);
  EXPECT_LE(v.max_hard_residual, 1e-6);
  EXPECT_TRUE(v.verdict_message.empty()) << v.verdict_message;  // the CLI's verdict on the released state
  ASSERT_EQ(v.design.user.size(), 1u);
  EXPECT_EQ(v.design.user[0].component, part);
  EXPECT_TRUE(v.can_undo);
  EXPECT_FALSE(v.is_busy);
  EXPECT_LE(worker.step_milliseconds().size(), path.size());  // coalesced targets are skipped
  EXPECT_GE(worker.step_milliseconds().size(), 1u);
  // The editor's drags went through the session, as an edit script's do: its report counts them.
  Command report{Command::Kind::kWriteReport};
  report.path = testing::ScratchPath("editor_report.json");
  worker.Post(report);
  worker.WaitIdle();
  std::ifstream in(report.path);
  nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["summary"]["drag_steps"]["count"].get<size_t>(), worker.step_milliseconds().size());
  EXPECT_EQ(j["summary"]["releases"]["count"].get<int>(), 1);
}

TEST_F(SolverWorkerTest, PausedDragsPlaceWithoutSolvingAndResumeSolves) {
  Command pause{Command::Kind::kPause};
  pause.value = 1;
  worker.Post(pause);
  Eigen::Vector3d target = start + Eigen::Vector3d(0, 0, 4);
  Drag({start + Eigen::Vector3d(0, 0, 2), target});
  WorkerView v = worker.View();
  EXPECT_TRUE(v.is_paused);
  EXPECT_EQ(v.design.position(part), start);  // not solved while paused
  ASSERT_EQ(v.design.user.size(), 1u);
  EXPECT_EQ(v.design.user[0].target, target);
  Command resume{Command::Kind::kPause};
  resume.value = 0;
  worker.Post(resume);
  worker.WaitIdle();
  v = worker.View();
  EXPECT_FALSE(v.is_paused);
  EXPECT_LT((v.design.position(part) - target).norm(), 0.5) << v.design.position(part).transpose();
  EXPECT_LE(v.max_hard_residual, 1e-6);
}

// A shape edit shows its valid state at once; the edited shape's own field follows from its
// thread without a command, and WaitIdle waits for it. Undo then leads to the state it came to.
TEST_F(SolverWorkerTest, AnEditedShapesOwnFieldArrivesOnItsOwnAndIsReSolvedIn) {
  Command shape{Command::Kind::kShapeEdit};
  shape.shape_edit.scale = {1.1, 1, 0.95};
  worker.Post(shape);
  worker.WaitIdle();
  WorkerView v = worker.View();
  ASSERT_FALSE(v.message_is_error) << v.message;
  EXPECT_EQ(v.last_action, "the edited shape's own distance field");
  EXPECT_FALSE(v.is_refining_shape);  // the status line no longer says it is being built
  EXPECT_TRUE(v.last_report.accepted());
  EXPECT_LE(v.max_hard_residual, v.hard_tolerance_mm);
  EXPECT_TRUE(v.containment_ok);
  EXPECT_EQ(v.undo_label, "edit shape");
  // Redo after undo gives the re-solved state, the one the window showed.
  worker.Post({Command::Kind::kUndo});
  worker.Post({Command::Kind::kRedo});
  worker.WaitIdle();
  WorkerView redone = worker.View();
  for (size_t i = 0; i < v.design.parts.size(); ++i)
    EXPECT_EQ(redone.design.position(static_cast<int>(i)), v.design.position(static_cast<int>(i))) << i;
}

// The shape panel's slider: while it moves each value is a preview, solved and shown with no
// undo entry and no field built; its release is the edit, which undo knows and whose own field
// follows.
TEST_F(SolverWorkerTest, ASliderPreviewsTheShapeAndItsReleaseIsTheEdit) {
  WorkerView opened = worker.View();
  for (double z : {1.02, 1.04, 1.06}) {
    Command preview{Command::Kind::kShapeEdit};
    preview.shape_edit.scale = {1, 1, z};
    preview.value = 1;
    worker.Post(preview);
  }
  worker.WaitIdle();
  WorkerView moving = worker.View();
  ASSERT_FALSE(moving.message_is_error) << moving.message;
  EXPECT_EQ(moving.shape_edit.scale.z(), 1.06);
  EXPECT_EQ(moving.last_action, "edit shape (preview)");
  EXPECT_FALSE(moving.is_refining_shape);  // a preview builds no field
  EXPECT_FALSE(moving.can_undo);
  EXPECT_LE(moving.max_hard_residual, moving.hard_tolerance_mm);
  EXPECT_TRUE(moving.containment_ok);
  Command release{Command::Kind::kShapeEdit};
  release.shape_edit.scale = {1, 1, 1.06};
  worker.Post(release);
  worker.WaitIdle();
  WorkerView released = worker.View();
  EXPECT_EQ(released.undo_label, "edit shape");
  EXPECT_EQ(released.last_action, "the edited shape's own distance field");
  EXPECT_TRUE(released.containment_ok);
  EXPECT_GT(released.shape_version, opened.shape_version);
}

TEST_F(SolverWorkerTest, UndoAndRedoCoverShapeAndFabricationEdits) {
  WorkerView opened = worker.View();
  Command shape{Command::Kind::kShapeEdit};
  shape.shape_edit.scale = {1, 1, 1.2};
  worker.Post(shape);
  Command fab{Command::Kind::kFabrication};
  fab.fabrication = opened.fabrication;
  fab.fabrication.min_gap = opened.fabrication.min_gap + 0.2;
  worker.Post(fab);
  worker.WaitIdle();
  WorkerView edited = worker.View();
  ASSERT_FALSE(edited.message_is_error) << edited.message;
  EXPECT_EQ(edited.shape_edit.scale.z(), 1.2);
  EXPECT_GT(edited.shape_version, opened.shape_version);
  EXPECT_EQ(edited.undo_label, "fabrication parameters");

  worker.Post({Command::Kind::kUndo});
  worker.Post({Command::Kind::kUndo});
  worker.WaitIdle();
  WorkerView undone = worker.View();
  EXPECT_TRUE(undone.shape_edit.is_identity());
  EXPECT_EQ(undone.fabrication.min_gap, opened.fabrication.min_gap);
  EXPECT_NEAR(BoundingBox(*undone.shape_mesh).max.z(), BoundingBox(*opened.shape_mesh).max.z(), 1e-12);
  for (size_t i = 0; i < opened.design.parts.size(); ++i)
    EXPECT_EQ(undone.design.position(static_cast<int>(i)), opened.design.position(static_cast<int>(i)));

  worker.Post({Command::Kind::kRedo});
  worker.Post({Command::Kind::kRedo});
  worker.WaitIdle();
  WorkerView redone = worker.View();
  EXPECT_EQ(redone.shape_edit, edited.shape_edit);
  EXPECT_EQ(redone.fabrication.min_gap, edited.fabrication.min_gap);
  for (size_t i = 0; i < edited.design.parts.size(); ++i)
    EXPECT_EQ(redone.design.position(static_cast<int>(i)), edited.design.position(static_cast<int>(i)));
  worker.Post({Command::Kind::kRedo});
  worker.WaitIdle();
  EXPECT_EQ(worker.View().message, "nothing to redo");
}

// The editor's Fit button: the worker runs the automatic fit, says what it kept, and the fit is
// one step of the undo history (undo brings back the drag made before it).
TEST_F(SolverWorkerTest, FitKeepsAValidContainedStateAndUndoesInOneStep) {
  Drag({start + Eigen::Vector3d(0, 0, 2)});
  worker.Post({Command::Kind::kFit});
  // What the editor's frame does after posting a drag target: wait a bounded time for the
  // commands, told whether they ran. A fit takes far longer than no time at all.
  EXPECT_FALSE(worker.WaitCommandsFor(0.0));
  EXPECT_TRUE(worker.WaitCommandsFor(600.0));
  EXPECT_FALSE(worker.View().is_busy);
  WorkerView v = worker.View();
  EXPECT_FALSE(v.is_fitting);
  EXPECT_NE(v.fit_message.find("fitted at"), std::string::npos) << v.fit_message;
  EXPECT_LE(v.max_hard_residual, 1e-6);
  EXPECT_TRUE(v.containment_ok);
  EXPECT_TRUE(v.design.user.empty());  // the fit starts from the template, not from the drag
  EXPECT_EQ(v.undo_label, "fit");
  worker.Post({Command::Kind::kUndo});
  worker.WaitIdle();
  v = worker.View();
  ASSERT_EQ(v.design.user.size(), 1u);
  EXPECT_EQ(v.design.user[0].component, part);
}

// The Solver panel's figures of the parts kept outside the shape: shown for a template that has
// them (ROTORS' propellers), as the design's report measures them; not for one that has none.
TEST(SolverWorkerOutsideParts, AreReportedForATemplateThatKeepsPartsOutside) {
  SolverWorker gears;
  WorkerView none = OpenAndWait(gears, "templates/gear_train.json", "assets/gearbox.obj", 96);
  ASSERT_TRUE(none.has_session) << none.message;
  EXPECT_FALSE(none.has_outside);
  SolverWorker rotors;
  WorkerView v = OpenAndWait(rotors, "templates/rotors.json", "assets/pickup.obj", 96);
  ASSERT_TRUE(v.has_session) << v.message;
  ASSERT_TRUE(v.has_outside);
  EXPECT_LT(v.outside_margin, 1e300);  // measured, not the empty check's placeholder
  EXPECT_EQ(v.outside_ok, v.outside_margin >= 0);
}

// The editor waits for input between frames; the worker wakes it after every command, a failed
// one included, so what it did is drawn at once.
TEST(SolverWorkerWakesTheWindow, AfterEveryCommand) {
  std::atomic<int> wakes{0};
  SolverWorker worker([&] { ++wakes; });
  Command open{Command::Kind::kOpen};
  open.template_path = "no/such/template.json";
  open.shape_path = "no/such/shape.obj";
  worker.Post(open);
  worker.WaitIdle();
  EXPECT_EQ(wakes.load(), 1);
  EXPECT_FALSE(worker.View().has_session);
  worker.Post({Command::Kind::kUndo});
  worker.WaitIdle();
  EXPECT_EQ(wakes.load(), 2);
}

TEST_F(SolverWorkerTest, BadEditsSayWhatIsWrongAndChangeNothing) {
  WorkerView before = worker.View();
  Command fab{Command::Kind::kFabrication};
  fab.fabrication = before.fabrication;
  fab.fabrication.min_teeth = 1;
  worker.Post(fab);
  worker.WaitIdle();
  WorkerView v = worker.View();
  EXPECT_TRUE(v.message_is_error);
  EXPECT_NE(v.message.find("minimum teeth"), std::string::npos) << v.message;
  EXPECT_EQ(v.fabrication.min_teeth, before.fabrication.min_teeth);
  Command shape{Command::Kind::kShapeEdit};
  shape.shape_edit.slabs.push_back({2, -50, 10});
  worker.Post(shape);
  worker.WaitIdle();
  v = worker.View();
  EXPECT_TRUE(v.message_is_error);
  EXPECT_NE(v.message.find("outside the shape"), std::string::npos) << v.message;
  EXPECT_TRUE(v.shape_edit.is_identity());
  Command open{Command::Kind::kOpenSession};
  open.path = "/nonexistent/session.json";
  worker.Post(open);
  worker.WaitIdle();
  v = worker.View();
  EXPECT_TRUE(v.message_is_error);
  EXPECT_NE(v.message.find("/nonexistent/session.json"), std::string::npos) << v.message;
  EXPECT_TRUE(v.has_session);  // the open session is kept
}

}  // namespace
}  // namespace cogform::gui
