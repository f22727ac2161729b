// Live edits of a session: shape edits, fabrication parameters, snapshots (undo) and session
// files, on the gear train in the project's gearbox.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "io/design_json.h"
#include "io/json_util.h"
#include "io/session_file.h"
#include "io/template_json.h"
#include "session/session.h"
#include "support/scratch.h"
#include "support/grid_cache.h"

namespace cogform {
namespace {

std::string Source(const std::string& p) { return std::string(COGFORM_SOURCE_DIR) + "/" + p; }

// voxels: the distance field's voxels along the shape's longest side (fewer for tests that build
// the fields of several edited shapes).
std::unique_ptr<Session> OpenGearbox(int voxels = SdfGridOptions{}.max_voxels_per_side) {
  SessionOptions o = testing::WithSharedGridCache();
  o.shape.grid.max_voxels_per_side = voxels;
  auto s = Session::Open(Source("templates/gear_train.json"), Source("assets/gearbox.obj"), o);
  EXPECT_TRUE(s.ok()) << s.error().message;
  return s.ok() ? std::move(*s) : nullptr;
}

double MaxHard(const Session& s) { return s.solver().MaxHardResidual(); }

void ExpectSameDesign(const Design& a, const Design& b) {
  ASSERT_EQ(a.parts.size(), b.parts.size());
  for (size_t i = 0; i < a.parts.size(); ++i) {
    for (int k = 0; k < 3; ++k) EXPECT_EQ(a.parts[i].x[k], b.parts[i].x[k]) << i;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(a.parts[i].d[k], b.parts[i].d[k]) << i;
    for (int k = 0; k < kScalarCount; ++k) EXPECT_EQ(a.parts[i].s[k], b.parts[i].s[k]) << i;
  }
  ASSERT_EQ(a.user.size(), b.user.size());
  for (size_t i = 0; i < a.user.size(); ++i) {
    EXPECT_EQ(a.user[i].component, b.user[i].component);
    EXPECT_EQ(a.user[i].target, b.user[i].target);
    EXPECT_EQ(a.user[i].priority, b.user[i].priority);
  }
}

void Drag(Session& s, const std::string& id, const Eigen::Vector3d& by) {
  int c = s.mechanism().IndexOf(id);
  Eigen::Vector3d start = s.design().position(c);
  ASSERT_TRUE(s.Apply({Edit::Kind::kDrag, c, {start + 0.5 * by, start + by}, true}).ok());
}

TEST(SessionEditing, ShapeEditRebuildsContainmentAndKeepsTheMechanismValid) {
  auto s = OpenGearbox();
  ASSERT_TRUE(s);
  Box3 before = BoundingBox(s->shape().mesh);
  ShapeEdit e;
  e.scale = {1.1, 1.0, 1.2};
  e.slabs.push_back({0, 0, 10});
  ASSERT_TRUE(s->EditShape(e).ok());
  Box3 after = BoundingBox(s->shape().mesh);
  EXPECT_NEAR(after.max.z(), before.max.z() * 1.2, 1e-9);
  EXPECT_NEAR(after.max.x(), before.max.x() * 1.1 + 10, 1e-9);
  EXPECT_EQ(s->shape_edit(), e);
  EXPECT_LE(MaxHard(*s), 1e-6);
  EXPECT_TRUE(s->VerifyContainment().is_ok);
  // The grid follows the edit: a point just beyond the old top is inside the new shape.
  Eigen::Vector3d p(0, 0, before.max.z() + 1);
  EXPECT_LT(s->shape().exact->SignedDistance(p), 0);
  double q[3] = {p.x(), p.y(), p.z()};
  EXPECT_LT(s->shape().grid->Distance(q), 0);
}

TEST(SessionEditing, AScriptsShapeStepIsTheShapeEditTimedToItsValidState) {
  auto by_script = OpenGearbox(96), by_call = OpenGearbox(96);
  ASSERT_TRUE(by_script && by_call);
  Edit step{Edit::Kind::kShape};
  step.shape.scale = {1.1, 1.0, 1.2};
  step.shape.slabs.push_back({0, 0, 10});
  ASSERT_TRUE(by_script->Apply(step).ok());
  // A script waits for the edited shape's own field (the same on any machine).
  EXPECT_FALSE(by_script->is_refining_shape());
  ASSERT_TRUE(by_call->EditShape(step.shape).ok());
  ASSERT_EQ(by_call->RefineShape(true), ShapeRefinement::kReSolved);
  EXPECT_EQ(by_script->shape_edit(), step.shape);
  ExpectSameDesign(by_script->design(), by_call->design());
  ASSERT_GE(by_script->log().size(), 2u);
  EXPECT_EQ(by_script->log().back().action, "exact shape field");
  const StepRecord& r = by_script->log()[by_script->log().size() - 2];
  EXPECT_EQ(r.action, "edit shape");
  EXPECT_TRUE(r.report.accepted());
  // Timed from the edit to its valid state (profile reports it; tests never judge the time).
  EXPECT_GT(r.report.milliseconds, 0);
  // One that cannot be applied is an error with the step's path, and changes nothing.
  Edit outside{Edit::Kind::kShape};
  outside.shape.slabs.push_back({0, 1e4, 5});
  outside.json_path = "edits[3]";
  auto refused = by_script->Apply(outside);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("edits[3]: "), std::string::npos) << refused.error().message;
  EXPECT_EQ(by_script->shape_edit(), step.shape);
}

// The edit's valid state comes first, in the loaded field read through the edit; the edited
// mesh's own field follows from its thread and the mechanism is re-solved in it. Both states are
// valid and inside the edited shape by Embree's exact distance.
TEST(SessionEditing, AShapeEditIsValidAtOnceAndTakesItsOwnFieldWhenBuilt) {
  auto s = OpenGearbox(96);
  ASSERT_TRUE(s);
  ShapeEdit e;
  e.scale = {0.95, 1.0, 1.1};
  e.slabs.push_back({0, 5, -6});
  ASSERT_TRUE(s->EditShape(e).ok());
  EXPECT_TRUE(s->log().back().report.accepted());
  EXPECT_TRUE(s->is_refining_shape());
  EXPECT_TRUE(s->shape().grid->is_warped());
  EXPECT_LE(MaxHard(*s), 1e-6);
  ContainmentCheck at_once = s->VerifyContainment();
  EXPECT_TRUE(at_once.is_ok) << at_once.worst_component << " " << at_once.min_margin_mm;
  ASSERT_EQ(s->RefineShape(true), ShapeRefinement::kReSolved);
  EXPECT_FALSE(s->is_refining_shape());
  EXPECT_FALSE(s->shape().grid->is_warped());
  EXPECT_EQ(s->log().back().action, "exact shape field");
  EXPECT_TRUE(s->log().back().report.accepted());
  EXPECT_LE(MaxHard(*s), 1e-6);
  EXPECT_TRUE(s->VerifyContainment().is_ok);
  EXPECT_EQ(s->RefineShape(true), ShapeRefinement::kNothing);  // nothing more to take

  // A uniform scale's warp is the scaled shape's own field: nothing is built on the side.
  ShapeEdit grow;
  grow.scale = {1.1, 1.1, 1.1};
  ASSERT_TRUE(s->EditShape(grow).ok());
  EXPECT_FALSE(s->is_refining_shape());
  EXPECT_TRUE(s->VerifyContainment().is_ok);

  // An edit made while a field is being built replaces it: the field taken is the newest edit's.
  ASSERT_TRUE(s->EditShape(e).ok());
  ShapeEdit other = e;
  other.slabs[0].amount_mm = 4;
  ASSERT_TRUE(s->EditShape(other).ok());
  ASSERT_EQ(s->RefineShape(true), ShapeRefinement::kReSolved);
  auto own = SdfGrid::Build(s->shape().mesh, s->options().shape.grid);
  ASSERT_TRUE(own.ok());
  EXPECT_EQ(s->shape().grid->ToBytes(), own->ToBytes());
}

// A preview (the editor's slider while it moves) is solved in the warped field and builds no
// field; the same edit made for good then builds it.
TEST(SessionEditing, APreviewBuildsNoFieldUntilTheEditIsMadeForGood) {
  auto s = OpenGearbox(96);
  ASSERT_TRUE(s);
  ShapeEdit e;
  e.scale = {1.0, 1.05, 0.97};
  ASSERT_TRUE(s->EditShape(e, false).ok());
  EXPECT_FALSE(s->is_refining_shape());
  EXPECT_TRUE(s->shape().grid->is_warped());
  EXPECT_TRUE(s->VerifyContainment().is_ok);
  const size_t steps = s->log().size();
  ASSERT_TRUE(s->EditShape(e).ok());
  EXPECT_EQ(s->log().size(), steps);  // nothing to solve again
  EXPECT_TRUE(s->is_refining_shape());
  ASSERT_EQ(s->RefineShape(true), ShapeRefinement::kReSolved);
  EXPECT_FALSE(s->shape().grid->is_warped());
  ASSERT_TRUE(s->EditShape(e).ok());  // in place with its own field: nothing to do
  EXPECT_FALSE(s->is_refining_shape());
}

TEST(SessionEditing, AnEditThatCannotBeAppliedLeavesTheSessionAsItWas) {
  auto s = OpenGearbox();
  ASSERT_TRUE(s);
  Design before = s->design();
  ShapeEdit e;
  e.slabs.push_back({0, 1e4, 5});
  auto r = s->EditShape(e);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("outside the shape"), std::string::npos);
  EXPECT_TRUE(s->shape_edit().is_identity());
  ExpectSameDesign(before, s->design());
}

TEST(SessionEditing, FabricationChangeResolvesAndAnImpossibleOneIsRefused) {
  auto s = OpenGearbox();
  ASSERT_TRUE(s);
  FabricationParameters f = s->mechanism().fabrication;
  double margin_before = s->VerifyContainment().min_margin_mm;
  f.min_gap += 0.3;
  ASSERT_TRUE(s->SetFabrication(f).ok());
  EXPECT_EQ(s->mechanism().fabrication.min_gap, f.min_gap);
  EXPECT_LE(MaxHard(*s), 1e-6);
  ContainmentCheck c = s->VerifyContainment();  // measured against the new d_O + d_gap
  EXPECT_TRUE(c.is_ok) << c.worst_component << " " << c.min_margin_mm << " (before " << margin_before << ")";
  FabricationParameters bad = f;
  bad.min_gap = -1;
  auto r = s->SetFabrication(bad);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("d_gap"), std::string::npos);
  EXPECT_EQ(s->mechanism().fabrication.min_gap, f.min_gap);
}

TEST(SessionEditing, SnapshotRestoresDesignFixedParametersFabricationAndShapeExactly) {
  auto s = OpenGearbox(96);  // coarse: the restored shape's own field is waited for below
  ASSERT_TRUE(s);
  SessionState start = s->Snapshot();
  int gear = s->mechanism().IndexOf("gear_mid");
  ASSERT_TRUE(s->Apply({Edit::Kind::kSet, gear, {}, true, true, slot::kTeeth, 22}).ok());
  Drag(*s, "axle_out", {0, 0, 4});
  ShapeEdit e;
  e.scale = {1, 1, 1.15};
  ASSERT_TRUE(s->EditShape(e).ok());
  SessionState edited = s->Snapshot();
  ASSERT_EQ(edited.fixed.size(), 1u);

  ASSERT_TRUE(s->RestoreSnapshot(start).ok());
  ExpectSameDesign(start.design, s->design());
  EXPECT_TRUE(s->solver().fixed_scalars().empty());
  EXPECT_TRUE(s->shape_edit().is_identity());

  ASSERT_TRUE(s->RestoreSnapshot(edited).ok());
  ExpectSameDesign(edited.design, s->design());
  EXPECT_TRUE(s->solver().IsFixed(gear, slot::kTeeth));
  EXPECT_EQ(s->shape_edit(), e);
  EXPECT_LE(MaxHard(*s), 1e-6);
  // The restored shape's own field is taken without a solve: the restoration stays exact.
  const size_t steps = s->log().size();
  EXPECT_EQ(s->RefineShape(true), ShapeRefinement::kTaken);
  EXPECT_FALSE(s->shape().grid->is_warped());
  EXPECT_EQ(s->log().size(), steps);
  ExpectSameDesign(edited.design, s->design());
}

TEST(SessionFile, SaveThenOpenGivesTheSameSessionBitForBit) {
  auto s = OpenGearbox();
  ASSERT_TRUE(s);
  Drag(*s, "axle_out", {0, 0, 4});
  int gear = s->mechanism().IndexOf("gear_mid");
  ASSERT_TRUE(s->Apply({Edit::Kind::kSet, gear, {}, true, true, slot::kTeeth, 21}).ok());
  ShapeEdit e;
  e.slabs.push_back({2, 5, 4});
  ASSERT_TRUE(s->EditShape(e).ok());
  FabricationParameters f = s->mechanism().fabrication;
  f.shell_thickness = 1.0;
  ASSERT_TRUE(s->SetFabrication(f).ok());

  std::string path = testing::ScratchPath("session_test.json");
  nlohmann::json view = {{"camera", {{"yaw", 0.25}, {"distance", 312.5}}}};
  ASSERT_TRUE(SaveSessionFile(path, *s, view).ok());
  nlohmann::json view_back;
  auto back = OpenSessionFile(path, &view_back, testing::SharedGridStore());
  ASSERT_TRUE(back.ok()) << back.error().message;
  ExpectSameDesign(s->design(), (*back)->design());
  EXPECT_EQ((*back)->shape_edit(), e);
  EXPECT_EQ((*back)->mechanism().fabrication.shell_thickness, 1.0);
  EXPECT_TRUE((*back)->solver().IsFixed(gear, slot::kTeeth));
  EXPECT_EQ(view_back, view);
  EXPECT_EQ(BoundingBox((*back)->shape().mesh).max, BoundingBox(s->shape().mesh).max);
  std::remove(path.c_str());
}

TEST(SessionFile, BrokenFilesGetErrorsThatNameWhereTheyAre) {
  auto s = OpenGearbox();
  ASSERT_TRUE(s);
  std::string path = testing::ScratchPath("session_bad.json");
  nlohmann::json good = SessionToJson(*s, nullptr);
  auto expect_error = [&](nlohmann::json j, const std::string& needle) {
    ASSERT_TRUE(WriteFileAtomically(path, j.dump()).ok());
    auto r = OpenSessionFile(path, nullptr, testing::SharedGridStore());
    ASSERT_FALSE(r.ok()) << needle;
    EXPECT_NE(r.error().message.find(needle), std::string::npos) << r.error().message;
  };
  nlohmann::json j = good;
  j["format"] = "something else";
  expect_error(j, "not a cogform session");
  j = good;
  j["version"] = 7;
  expect_error(j, "version");
  j = good;
  j["shape"] = "/nonexistent/shape.obj";
  expect_error(j, "/nonexistent/shape.obj");
  j = good;
  j["shape_edit"]["slabs"] = {{{"axis", "w"}, {"cut", 0}, {"amount", 1}}};
  expect_error(j, "shape_edit.slabs[0].axis");
  j = good;
  j["design"]["components"][0]["position"] = {0, 0};
  expect_error(j, "components[0].position");
  j = good;
  j["design"]["shape"]["scale"] = 3.0;
  expect_error(j, "placed differently");
  // A state that breaks the mechanism and cannot be repaired is refused, not shown as solved.
  j = good;
  for (auto& c : j["design"]["components"]) c["position"] = {1e4, 1e4, 1e4};
  ASSERT_TRUE(WriteFileAtomically(path, j.dump()).ok());
  auto r = OpenSessionFile(path, nullptr, testing::SharedGridStore());
  if (r.ok()) {
    EXPECT_LE(MaxHard(**r), 1e-6);  // repaired by projection
  } else {
    EXPECT_NE(r.error().message.find("violates hard constraints"), std::string::npos) << r.error().message;
  }
  // Broken JSON names the line and column.
  ASSERT_TRUE(WriteFileAtomically(path, "{\n  \"format\": \"cogform-session\",\n  oops\n}").ok());
  r = OpenSessionFile(path, nullptr, testing::SharedGridStore());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find(path + ":3:"), std::string::npos) << r.error().message;
  std::remove(path.c_str());
}


// The parse step alone (what the fuzz target "session" runs): the references resolved against the
// file's folder, the options and the design read, nothing the file names opened.
TEST(SessionFile, ParsesWithoutOpeningWhatItNames) {
  auto s = OpenGearbox();
  ASSERT_TRUE(s);
  Drag(*s, "axle_out", {0, 0, 4});
  nlohmann::json j = SessionToJson(*s, {{"camera", {{"yaw", 0.5}}}});
  j["template"] = "../templates/gear_train.json";
  j["shape"] = "/nowhere/gearbox.obj";  // not opened
  auto contents = ParseSessionFile(j.dump(), "/some/folder/session.json");
  ASSERT_TRUE(contents.ok()) << contents.error().message;
  EXPECT_EQ(contents->template_path, "/some/templates/gear_train.json");
  EXPECT_EQ(contents->shape_path, "/nowhere/gearbox.obj");
  EXPECT_EQ(contents->view["camera"]["yaw"], 0.5);
  auto state = ReadSessionState(*contents, "session.json", s->mechanism());
  ASSERT_TRUE(state.ok()) << state.error().message;
  ExpectSameDesign(state->design, s->design());
  // The fuzz target's seed is a whole session of DRIVETRAIN that reads to the end.
  auto seed = ReadTextFile(Source("tests/fuzz/seeds/session/drivetrain_car.json"));
  ASSERT_TRUE(seed.ok()) << seed.error().message;
  auto seeded = ParseSessionFile(*seed, "seed.json");
  ASSERT_TRUE(seeded.ok()) << seeded.error().message;
  auto drivetrain = LoadTemplate(Source("templates/drivetrain.json"));
  ASSERT_TRUE(drivetrain.ok());
  EXPECT_TRUE(ReadSessionState(*seeded, "seed.json", *drivetrain).ok());
  // A wrong type anywhere is a message with its JSON path, not an exception.
  j["shape_options"]["size_mm"] = "big";
  auto bad = ParseSessionFile(j.dump(), "s.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("shape_options.size_mm"), std::string::npos) << bad.error().message;
  // A negative size is refused, as the CLI refuses --shape-size -5, not read as "the file's own size".
  j["shape_options"]["size_mm"] = -5;
  auto negative = ParseSessionFile(j.dump(), "s.json");
  ASSERT_FALSE(negative.ok());
  EXPECT_NE(negative.error().message.find("s.json: shape_options.size_mm: must be positive"), std::string::npos)
      << negative.error().message;
}

}  // namespace
}  // namespace cogform
