#include "fabrication/fab_export.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <mutex>
#include <thread>

#include "fabrication/render_parts.h"
#include "io/json_util.h"
#include "io/mesh_3mf.h"
#include "io/mesh_io.h"
#include "io/png_image.h"
#include "util/parallel_for.h"

namespace cogform {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json Vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }
json BoxJson(const Box3& b) {
  if (b.empty()) return nullptr;
  return {{"min", Vec(b.min)}, {"max", Vec(b.max)}};
}

double Round(double v, double unit = 1e-4) { return std::round(v / unit) * unit; }

// A picture of the parts: the body cut open, every part in its own colour.
RgbImage Preview(const Fabrication& f) {
  std::vector<RenderedMesh> meshes;
  Box3 box;
  for (size_t k = 0; k < f.parts.size(); ++k) {
    meshes.push_back({&f.parts[k].mesh, PartColour(static_cast<int>(k)), f.parts[k].is_body});
    Box3 b = BoundingBox(f.parts[k].mesh);
    if (!b.empty()) box.Extend(b.min), box.Extend(b.max);
  }
  return RenderParts(meshes, ViewOf(box, 960, 720));
}

}  // namespace

std::string PartFileName(const std::string& part) {
  std::string s = part;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  if (s.empty() || s[0] == '.') s = "part_" + s;
  return s + ".stl";
}

namespace {

// A staging folder beside the output folder's content: files are written there and moved in at
// the end, so a failed or cancelled export leaves what was there before.
Result<fs::path> MakeStage(const std::string& out_dir) {
  if (auto folder = PrepareOutputFolder(out_dir); !folder) return folder.error();
  std::error_code ec;
  fs::path stage = fs::path(out_dir) / (".cogform-export-" + std::to_string(getpid()));
  fs::remove_all(stage, ec);
  fs::create_directories(stage, ec);
  if (ec) return MakeError(out_dir + ": cannot write into the output folder (" + ec.message() + ")");
  return stage;
}

// The files of the parts into the stage (all but fabrication.json), as tasks taken by whichever
// core is free, the longest first: the grids, the 3MF, the picture, then the STL files.
Status WritePartFiles(const Fabrication& f, const FabOptions& options, const ExportInfo& info, const fs::path& stage,
                      const Progress& progress) {
  std::vector<Named3mfObject> objects;
  for (const auto& p : f.parts) objects.push_back({p.name, &p.mesh});
  std::vector<std::pair<std::string, const FabGrid*>> grids = {{"shape", &f.shell.shape}, {"shell", &f.shell.shell}};
  if (f.fixation_grid.active_voxels() > 0) grids.push_back({"fixations", &f.fixation_grid});
  for (const auto& c : f.cutaways) grids.push_back({"cut/" + c.owner + (c.cuts == "body" ? "" : "@" + c.cuts), &c.grid});
  for (const auto& p : f.parts) grids.push_back({"part/" + p.name, &p.grid});
  std::map<std::string, double> meta = {{"d_O_mm", f.solid ? -1 : f.d_O}, {"d_gap_mm", f.d_gap}, {"voxel_mm", f.voxel_mm},
                                        {"chord_tolerance_mm", options.chord_tolerance_mm}, {"backlash_mm", options.backlash_mm}};
  std::map<std::string, std::string> text = {{"generator", "cogform export"}, {"template", info.template_name},
                                             {"shape", info.shape_file}};
  std::vector<std::function<Status()>> tasks;
  tasks.push_back([&] {
    return FabGrid::WriteVdb((stage / "fabrication.vdb").string(), grids, meta, text, FabGrid::VdbValues::kHalf);
  });
  tasks.push_back([&] { return Write3mf(objects, (stage / "parts.3mf").string()); });
  tasks.push_back([&] { return WritePng(Preview(f), (stage / "preview.png").string()); });
  for (size_t p = 0; p < f.parts.size(); ++p)
    tasks.push_back([&, p] { return WriteBinaryStl(f.parts[p].mesh, (stage / PartFileName(f.parts[p].name)).string()); });
  std::vector<Status> done(tasks.size(), Ok{});
  std::atomic<size_t> finished{0};
  ParallelFor(tasks.size(), [&](size_t i) {
    if (progress.cancelled()) return;
    done[i] = tasks[i]();
    progress.Update("write the files", double(++finished) / tasks.size());
  });
  for (const auto& st : done)
    if (!st) return st.error();
  if (progress.cancelled()) return Progress::CancelledError();
  return Ok{};
}

// fabrication.json into the stage, then everything moved into the output folder.
Status FinishExport(const Fabrication& f, const FabChecks& checks, const FabOptions& options, const ExportInfo& info,
                    const std::string& out_dir, const fs::path& stage,
                    const std::vector<FabStage>& more_stages, const Progress& progress) {
  std::error_code ec;
  std::vector<std::string> files;
  for (const auto& p : f.parts) files.push_back(PartFileName(p.name));
  files.push_back("parts.3mf");
  files.push_back("fabrication.vdb");
  files.push_back("preview.png");
  if (!progress.Update("write fabrication.json", 1)) return Progress::CancelledError();

  // The report.
  json j;
  j["format"] = "cogform-fabrication";
  j["version"] = 1;
  j["template"] = {{"file", info.template_file}, {"name", info.template_name}};
  j["shape"] = info.shape_file;
  j["design"] = info.design_file;
  if (!info.segmentation_file.empty()) j["segmentation"] = info.segmentation_file;
  j["options"] = info.options;
  j["parameters"] = {{"d_O_mm", f.solid ? json(nullptr) : json(f.d_O)}, {"solid", f.solid}, {"d_gap_mm", f.d_gap},
                     {"voxel_mm", f.voxel_mm}, {"chord_tolerance_mm", options.chord_tolerance_mm},
                     {"backlash_mm", options.backlash_mm}, {"press_fit_mm", options.press_fit_mm},
                     {"adaptivity", options.adaptivity},
                     {"assembly", options.assembly == AssemblyMode::kPrintInPlace ? "print-in-place" : "separate"},
                     {"sweep_samples_per_run", f.generation_samples}, {"check_samples_per_run", f.check_samples}};
  json parts = json::array();
  for (size_t p = 0; p < f.parts.size(); ++p) {
    const PrintedPart& part = f.parts[p];
    const PartReport& r = checks.parts[p];
    json pj = {{"name", part.name}, {"file", PartFileName(part.name)}, {"moves", !part.is_body && !part.motion.is_identity()},
               {"voxel_mm", part.voxel_mm}, {"triangles", r.triangles}, {"vertices", r.vertices},
               {"volume_mm3", Round(r.volume_mm3, 0.01)}, {"area_mm2", Round(r.area_mm2, 0.01)}, {"bounding_box", BoxJson(r.box)},
               {"closed", r.topology.is_closed()}, {"oriented", r.topology.is_consistently_oriented()},
               {"boundary_edges", r.topology.boundary_edges}, {"non_manifold_edges", r.topology.non_manifold_edges},
               {"degenerate_triangles", r.topology.degenerate_triangles}, {"pieces", r.pieces},
               {"self_intersections", r.self_intersections},
               {"thinnest_wall_mm", Round(r.thinnest_wall_mm)}, {"thinnest_wall_at", Vec(r.thinnest_wall_at)}};
    pj["components"] = part.component_ids;
    parts.push_back(pj);
  }
  j["parts"] = parts;
  json cuts = json::array();
  for (const auto& c : f.cutaways)
    cuts.push_back({{"component", c.owner}, {"cut_from", c.cuts}, {"poses", c.poses}, {"source_poses", c.source_poses},
                    {"chord_bound_mm", Round(c.chord_bound_mm)}, {"growth_mm", Round(c.growth_mm)},
                    {"removed_volume_mm3", Round(c.removed_mm3, 0.1)}, {"subtracted", c.is_subtracted},
                    {"voxel_mm", c.grid.voxel()}});
  j["cutaways"] = cuts;
  json fix = json::array();
  for (const auto& x : f.fixations)
    fix.push_back({{"component", x.owner}, {"kind", x.kind}, {"anchor", Vec(x.anchor)}, {"direction", Vec(x.direction)},
                   {"length_mm", Round(x.length, 0.01)}});
  j["fixations"] = fix;
  json joints = json::array();
  for (const auto& jc : f.joints) joints.push_back({{"what", jc.why}, {"bore_clearance_mm", jc.clearance}});
  j["joints"] = joints;
  json pairs = json::array();
  for (const auto& pr : checks.pairs) {
    pairs.push_back({{"a", f.parts[pr.a].name}, {"b", f.parts[pr.b].name}, {"kind", pr.kind},
                     {"worst_mm", pr.kind == "pressed" ? json(nullptr) : json(Round(pr.worst_mm))},
                     {"required_mm", Round(pr.required_mm)}, {"ok", pr.is_ok()},
                     {"run", pr.run == PairReport::kEveryAngle ? json("every angle of the turn")
                             : pr.run < 0 ? json("design pose")
                             : json(pr.run < static_cast<int>(f.run_names.size()) ? f.run_names[pr.run] : "")},
                     {"sample", pr.sample}, {"at", Vec(pr.at)}});
    if (std::isfinite(pr.worst_at_most_mm)) pairs.back()["worst_at_most_mm"] = Round(pr.worst_at_most_mm);
  }
  j["checks"] = {{"ok", checks.is_ok()}, {"failures", checks.failures}, {"thin_walls", checks.thin_walls},
                 {"tolerance_mm", checks.tolerance_mm}, {"poses", checks.poses}, {"pairs", pairs}};
  j["notes"] = f.notes;
  j["warnings"] = f.warnings;
  json stages = json::array();
  for (const auto& s : f.stages) stages.push_back({{"step", s.name}, {"seconds", Round(s.seconds, 0.001)}});
  for (const auto& s : more_stages) stages.push_back({{"step", s.name}, {"seconds", Round(s.seconds, 0.001)}});
  j["stages"] = stages;
  files.push_back("fabrication.json");
  j["files"] = files;
  Status st = WriteFileAtomically((stage / "fabrication.json").string(), j.dump(2) + "\n");
  if (!st) return st.error();
  if (progress.cancelled()) return Progress::CancelledError();

  // Files of an earlier export that this one does not write go; then everything moves in.
  std::string old_report = (fs::path(out_dir) / "fabrication.json").string();
  if (fs::exists(old_report)) {
    auto old = ReadJsonFile(old_report);
    if (old && old->is_object() && old->contains("files") && (*old)["files"].is_array())
      for (const auto& name : (*old)["files"])
        if (name.is_string() && std::find(files.begin(), files.end(), name.get<std::string>()) == files.end() &&
            name.get<std::string>().find('/') == std::string::npos)
          fs::remove(fs::path(out_dir) / name.get<std::string>(), ec);
  }
  for (const auto& name : files) {
    fs::rename(stage / name, fs::path(out_dir) / name, ec);
    if (ec) return MakeError((fs::path(out_dir) / name).string() + ": cannot move into place (" + ec.message() + ")");
  }
  return Ok{};
}

// Runs f(stage) and removes the stage whatever happened.
template <typename F>
auto InStage(const std::string& out_dir, const F& f) -> decltype(f(fs::path())) {
  auto stage = MakeStage(out_dir);
  if (!stage) return stage.error();
  auto result = f(*stage);
  std::error_code ignore;
  fs::remove_all(*stage, ignore);
  return result;
}

}  // namespace

Status WriteFabrication(const Fabrication& f, const FabChecks& checks, const FabOptions& options, const ExportInfo& info,
                        const std::string& out_dir, const Progress& progress) {
  return InStage(out_dir, [&](const fs::path& stage) -> Status {
    Status st = WritePartFiles(f, options, info, stage, progress);
    if (!st) return st;
    return FinishExport(f, checks, options, info, out_dir, stage, {}, progress);
  });
}

Result<FabChecks> CheckAndWriteFabrication(const Fabrication& f, const FabOptions& options, const ExportInfo& info,
                                           const std::string& out_dir, const Progress& progress) {
  // One bar for both: the mean of the two fractions, under one name.
  std::mutex mutex;
  double fractions[2] = {0, 0};
  auto part_of = [&](int k) {
    return Progress([&, k](const std::string&, double fraction) {
      std::lock_guard<std::mutex> lock(mutex);
      fractions[k] = fraction;
      return progress.Update("check the meshes and write the files", 0.5 * (fractions[0] + fractions[1]));
    });
  };
  Progress checking = part_of(0), writing = part_of(1);
  return InStage(out_dir, [&](const fs::path& stage) -> Result<FabChecks> {
    auto start = std::chrono::steady_clock::now();
    FabChecks checks;
    std::thread checker([&] { checks = CheckFabrication(f, options, checking); });
    Status written = WritePartFiles(f, options, info, stage, writing);
    if (!written) checking.Cancel();
    checker.join();
    if (!written) return written.error();
    if (checking.cancelled() || progress.cancelled()) return Progress::CancelledError();
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    Status st = FinishExport(f, checks, options, info, out_dir, stage,
                             {{"check the meshes and write the files", seconds}}, progress);
    if (!st) return st.error();
    return checks;
  });
}

}  // namespace cogform
