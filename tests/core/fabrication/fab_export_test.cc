#include "fabrication/fab_export.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fabrication/mesh_topology.h"
#include "io/edit_script.h"
#include "io/json_util.h"
#include "io/mesh_3mf.h"
#include "io/mesh_io.h"
#include "session/session.h"
#include "support/shapes.h"
#include "support/scratch.h"
#include "support/grid_cache.h"

namespace cogform {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// GEAR-TRAIN in the project's gearbox: small enough to export in a few seconds at 0.3 mm.
struct GearboxExport {
  std::unique_ptr<Session> session;
  FabOptions options;
  GearboxExport() {
    std::string src = COGFORM_SOURCE_DIR;
    auto s = Session::Open(src + "/templates/gear_train.json", src + "/assets/gearbox.obj", testing::WithSharedGridCache());
    EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message);
    session = std::move(*s);
    auto edits = LoadEditScript(src + "/templates/edits/gear_train_gearbox.json", session->mechanism());
    EXPECT_TRUE(edits.ok());
    EXPECT_TRUE(session->ApplyAll(*edits).ok());
    Edit whole;
    whole.kind = Edit::Kind::kRoundTeeth;
    EXPECT_TRUE(session->Apply(whole).ok());
    options.voxel_mm = 0.3;
  }
  Result<Fabrication> Make(const FabOptions& with, const Progress& progress = Progress()) const {
    FabInput in;
    in.mechanism = &session->mechanism(), in.design = &session->design(), in.shape = &session->shape();
    in.options = with;
    return Fabricate(in, progress);
  }
  Result<Fabrication> Make() const { return Make(options); }
};

// Every test only reads it: made once per process (ctest gives each test its own, where the
// shared grid cache saves the most of opening it).
const GearboxExport& Gearbox() {
  static const GearboxExport* made = new GearboxExport();
  return *made;
}

TEST(FabExport, FilesReadBackWithTheirPartsGridsAndChecks) {
  const GearboxExport& g = Gearbox();
  auto f = g.Make();
  ASSERT_TRUE(f.ok()) << f.error().message;
  std::string dir = testing::ScratchPath("export_roundtrip");
  fs::remove_all(dir);
  ExportInfo info;
  info.template_name = "GEAR-TRAIN";
  // The checks and the files side by side, as the CLI and the editor run them: the same checks
  // as on their own, and one bar for both.
  std::set<std::string> stages;
  Progress seen([&](const std::string& stage, double) {
    stages.insert(stage);
    return true;
  });
  auto checked = CheckAndWriteFabrication(*f, g.options, info, dir, seen);
  ASSERT_TRUE(checked.ok()) << checked.error().message;
  const FabChecks& checks = *checked;
  EXPECT_TRUE(checks.is_ok()) << (checks.failures.empty() ? "" : checks.failures[0]);
  FabChecks alone = CheckFabrication(*f, g.options, Progress());
  ASSERT_EQ(alone.pairs.size(), checks.pairs.size());
  for (size_t k = 0; k < alone.pairs.size(); ++k) EXPECT_EQ(alone.pairs[k].worst_mm, checks.pairs[k].worst_mm);
  EXPECT_TRUE(stages.count("check the meshes and write the files"));
  // The meshes were counted free of crossing faces when they were made; the check agrees.
  for (const auto& part : f->parts) {
    EXPECT_EQ(part.self_intersections, 0) << part.name;
    EXPECT_EQ(CountSelfIntersections(part.mesh, nullptr), 0) << part.name;
  }
  // One STL per part, with the part's triangles.
  for (const auto& part : f->parts) {
    auto m = ReadMesh(dir + "/" + PartFileName(part.name));
    ASSERT_TRUE(m.ok()) << part.name;
    EXPECT_EQ(m->triangles.size(), part.mesh.triangles.size()) << part.name;
  }
  // The 3MF has one object per part, named after it.
  auto objects = Read3mf(dir + "/parts.3mf");
  ASSERT_TRUE(objects.ok()) << objects.error().message;
  ASSERT_EQ(objects->size(), f->parts.size());
  for (size_t k = 0; k < objects->size(); ++k) {
    EXPECT_EQ((*objects)[k].name, f->parts[k].name);
    EXPECT_EQ((*objects)[k].triangles, static_cast<int>(f->parts[k].mesh.triangles.size()));
  }
  // The grids and their parameters.
  std::map<std::string, std::string> meta;
  auto grids = FabGrid::ReadVdb(dir + "/fabrication.vdb", &meta);
  ASSERT_TRUE(grids.ok()) << grids.error().message;
  std::set<std::string> names;
  for (const auto& [name, grid] : *grids) names.insert(name);
  for (const char* want : {"shape", "shell", "part/body", "cut/pinion", "cut/motor"}) EXPECT_TRUE(names.count(want)) << want;
  EXPECT_EQ(meta["d_gap_mm"], "0.4");
  EXPECT_EQ(meta["voxel_mm"], "0.3");
  // The report lists every file and every part.
  auto report = ReadJsonFile(dir + "/fabrication.json");
  ASSERT_TRUE(report.ok());
  EXPECT_TRUE((*report)["checks"]["ok"].get<bool>());
  EXPECT_EQ((*report)["parts"].size(), f->parts.size());
  EXPECT_TRUE(fs::exists(dir + "/preview.png"));
  for (const auto& file : (*report)["files"]) EXPECT_TRUE(fs::exists(dir + "/" + file.get<std::string>())) << file;
}

TEST(FabExport, ACancelledExportLeavesTheEarlierOneAndALaterOneItsOwnFiles) {
  const GearboxExport& g = Gearbox();
  FabOptions options = g.options;
  std::string dir = testing::ScratchPath("export_replace");
  fs::remove_all(dir);
  options.split = SplitPlane{Eigen::Vector3d(0, 0, 30), Eigen::Vector3d::UnitZ(), true};
  auto split = g.Make(options);
  ASSERT_TRUE(split.ok()) << split.error().message;
  FabChecks checks = CheckFabrication(*split, options, Progress());
  ASSERT_TRUE(WriteFabrication(*split, checks, options, ExportInfo(), dir, Progress()).ok());
  ASSERT_TRUE(fs::exists(dir + "/body_upper.stl"));
  std::string before = Slurp(dir + "/fabrication.json");
  // Cancelled while writing: nothing of it shows.
  Progress stop([](const std::string& stage, double) { return stage.find("write") == std::string::npos; });
  options.split.reset();
  auto whole = g.Make(options);
  ASSERT_TRUE(whole.ok());
  FabChecks whole_checks = CheckFabrication(*whole, options, Progress());
  auto cancelled = CheckAndWriteFabrication(*whole, options, ExportInfo(), dir, stop);
  ASSERT_FALSE(cancelled.ok());
  EXPECT_TRUE(Progress::Cancelled(cancelled.error()));
  EXPECT_EQ(Slurp(dir + "/fabrication.json"), before);
  EXPECT_TRUE(fs::exists(dir + "/body_upper.stl"));
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().filename().string().rfind(".cogform", 0), std::string::npos);
  // Written through: the halves of the split are gone, the whole body is there.
  ASSERT_TRUE(WriteFabrication(*whole, whole_checks, options, ExportInfo(), dir, Progress()).ok());
  EXPECT_FALSE(fs::exists(dir + "/body_upper.stl"));
  EXPECT_TRUE(fs::exists(dir + "/body.stl"));
}

TEST(FabExport, AFolderThatCannotBeWrittenIsSaid) {
  std::string path = testing::ScratchPath("not_a_folder");
  { std::ofstream(path) << "x"; }
  Fabrication empty;
  auto st = WriteFabrication(empty, FabChecks(), FabOptions(), ExportInfo(), path, Progress());
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("cannot create the output folder"), std::string::npos) << st.error().message;
  EXPECT_FALSE(WriteFabrication(empty, FabChecks(), FabOptions(), ExportInfo(), "", Progress()).ok());
}

// What a cutaway cut off a part is dropped only when it is a crumb: tiny, or holding nothing and
// small beside the part or too thin to print. The skin left over a ROTORS wheel that sat against
// the car's side (a 32 mm disc, 0.3 mm on average, 109 mm^3: 0.22 % of the body) failed the
// export's one-piece check before the thin rule.
TEST(FabCrumbs, TheSkinOverAWheelIsDroppedAndAPieceWorthPrintingIsNot) {
  const double body = 50000, wall = 0.6;
  Mesh skin = testing::MakeBox({0, 0, 0}, {30, 0.3, 30});       // 270 mm^3, 2 V / A = 0.29 mm
  Mesh block = testing::MakeBox({0, 0, 0}, {6, 6, 6});          // 216 mm^3, 2 V / A = 2 mm
  Mesh speck = testing::MakeBox({0, 0, 0}, {0.9, 0.9, 0.9});    // under 1 mm^3
  Mesh crumb = testing::MakeBox({0, 0, 0}, {4, 4, 4});          // 64 mm^3: 0.13 % of the body
  EXPECT_TRUE(IsLooseCrumb(skin, SignedVolume(skin), body, false, wall));
  EXPECT_FALSE(IsLooseCrumb(skin, SignedVolume(skin), body, true, wall)) << "a thin piece that holds a part stays, for the check to report";
  EXPECT_FALSE(IsLooseCrumb(block, SignedVolume(block), body, false, wall));
  EXPECT_TRUE(IsLooseCrumb(speck, SignedVolume(speck), body, true, wall));
  EXPECT_TRUE(IsLooseCrumb(crumb, SignedVolume(crumb), body, false, wall));
  EXPECT_FALSE(IsLooseCrumb(crumb, SignedVolume(crumb), body, true, wall));
  EXPECT_FALSE(IsLooseCrumb(skin, SignedVolume(skin), SignedVolume(skin), false, wall)) << "the largest piece is the part";
}

TEST(FabCheck, PartsTooCloseAreNamedWithTheirDistance) {
  // Two boxes 0.2 mm apart, still: the check must fail them against d_gap 0.4.
  Fabrication f;
  f.d_gap = 0.4, f.voxel_mm = 0.1;
  for (int k = 0; k < 2; ++k) {
    PrintedPart p;
    p.name = k ? "lid" : "body";
    p.is_body = k == 0;
    p.voxel_mm = 0.1;
    p.mesh = testing::MakeBox({k ? 10.2 : 0.0, 0, 0}, {k ? 20.0 : 10.0, 10, 10});
    p.motion = p.check_motion = StillTrack();
    f.parts.push_back(std::move(p));
  }
  FabChecks c = CheckFabrication(f, FabOptions(), Progress());
  ASSERT_FALSE(c.is_ok());
  ASSERT_EQ(c.failures.size(), 1u);
  EXPECT_NE(c.failures[0].find("parts 'body' and 'lid' come 0.200 mm apart"), std::string::npos) << c.failures[0];
  // Apart by more than d_gap, they pass.
  f.parts[1].mesh = testing::MakeBox({10.5, 0, 0}, {20, 10, 10});
  EXPECT_TRUE(CheckFabrication(f, FabOptions(), Progress()).is_ok());
}

}  // namespace
}  // namespace cogform
