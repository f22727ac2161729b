// cogform: the headless command line. Thin by design: parse arguments, call core, print, and
// map failures to exit codes (0 ok, 1 bad input, 2 bad usage, 3 the result is not valid).
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <malloc.h>
#include <unistd.h>
#include <filesystem>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "fabrication/assembly.h"
#include "fabrication/component_solid.h"
#include "fabrication/fab_check.h"
#include "fabrication/fab_export.h"
#include "io/file_cache.h"
#include "io/design_json.h"
#include "io/edit_script.h"
#include "io/json_util.h"
#include "io/simulation_json.h"
#include "kinematics/forward_simulation.h"
#include "kinematics/motion_verdict.h"
#include "model/catalogue_tables.h"
#include "io/template_json.h"
#include "session/session.h"

using namespace cogform;

namespace {

constexpr int kBadInput = 1, kBadUsage = 2, kInvalidResult = 3;

const char* kUsage =
    "usage:\n"
    "  cogform retarget --template T --shape MESH [--shape-size MM] [--shape-up x|y|z|auto] [--shape-yaw DEG]\n"
    "                   [--offset X,Y,Z] [--design DESIGN.json] [--edits EDITS.json] [--method fast|paper]\n"
    "                   [--segmentation SEG.json] [--fractional-teeth] [--no-fit] [--fit-seconds S]\n"
    "                   [--no-continue-drags] --out DIR\n"
    "  cogform profile  --template T --shape MESH [shape options] --edits EDITS.json\n"
    "                   [--method fast|paper|both] [--segmentation SEG.json] [--no-continue-drags] [--json FILE]\n"
    "  cogform simulate --template T --shape MESH [shape options] [--design DESIGN.json] [--samples N]\n"
    "                   [--segmentation SEG.json] --out DIR\n"
    "  cogform export   --template T --shape MESH [shape options] --design DESIGN.json --out DIR\n"
    "                   [--segmentation SEG.json] [--voxel MM] [--solid] [--split-plane X,Y,Z[:NX,NY,NZ]]\n"
    "                   [--assembly print-in-place|separate] [--chord MM] [--backlash MM] [--adaptivity A]\n"
    "                   [--cache DIR|none]\n"
    "  cogform catalogue  prints the component types and connections a template may use (FORMAT.md's tables)\n"
    "shape options: [--shape-size MM] [--shape-up x|y|z|auto] [--shape-yaw DEG] [--offset X,Y,Z] [--cache DIR|none]\n"
    "  --cache: where the shape's distance field (and the export's shell) are kept between runs;\n"
    "  default $XDG_CACHE_HOME/cogform or ~/.cache/cogform, at most 2 GiB\n";

struct Args {
  std::map<std::string, std::string> values;
  std::string error;
};

// known: options that take a value; flags: options that take none (their value reads "1").
Args ParseArgs(int argc, char** argv, const std::vector<std::string>& known, const std::vector<std::string>& flags = {}) {
  Args a;
  for (int i = 2; i < argc; ++i) {
    std::string k = argv[i];
    bool ok = false, flag = false;
    for (const auto& n : known) ok |= k == "--" + n;
    for (const auto& n : flags) flag |= k == "--" + n;
    if (flag) {
      a.values[k.substr(2)] = "1";
      continue;
    }
    if (!ok) {
      a.error = "unknown option '" + k + "'";
      return a;
    }
    if (i + 1 >= argc) {
      a.error = "option '" + k + "' needs a value";
      return a;
    }
    a.values[k.substr(2)] = argv[++i];
  }
  return a;
}

int Fail(int code, const std::string& message) {
  std::fprintf(stderr, "cogform: %s\n", message.c_str());
  return code;
}

// --cache DIR, none for no cache, or the default folder.
std::string CacheDirFrom(const Args& a) {
  auto it = a.values.find("cache");
  if (it == a.values.end()) return DefaultCacheDir();
  return it->second == "none" ? "" : it->second;
}

Result<SessionOptions> SessionOptionsFrom(const Args& a) {
  SessionOptions o;
  if (std::string dir = CacheDirFrom(a); !dir.empty()) o.shape.grid.store = std::make_shared<FileSdfStore>(dir);
  auto number = [&](const std::string& key, double* out) -> Status {
    auto it = a.values.find(key);
    if (it == a.values.end()) return Ok{};
    char* end = nullptr;
    *out = std::strtod(it->second.c_str(), &end);
    if (end == it->second.c_str() || *end != '\0' || !std::isfinite(*out))
      return MakeError("--" + key + " takes a number, not '" + it->second + "'");
    return Ok{};
  };
  for (auto [key, out] : {std::pair{"shape-size", &o.shape.size_mm}, std::pair{"shape-yaw", &o.shape.yaw_deg}}) {
    auto s = number(key, out);
    if (!s) return s.error();
  }
  if (a.values.count("shape-size") && !(o.shape.size_mm > 0)) return MakeError("--shape-size must be positive");
  if (a.values.count("shape-up")) {
    auto up = ParseUpAxis(a.values.at("shape-up"));
    if (!up) return up.error();
    o.shape.up = *up;
  }
  if (a.values.count("offset")) {
    auto offset = ParseOffset(a.values.at("offset"));
    if (!offset) return offset.error();
    o.has_offset = true;
    o.offset = *offset;
  }
  if (a.values.count("design")) o.design_path = a.values.at("design");
  if (a.values.count("segmentation")) o.segmentation_path = a.values.at("segmentation");
  if (a.values.count("method")) {
    const std::string& m = a.values.at("method");
    if (m == "fast") o.solver.method = ProjectionMethod::kFast;
    else if (m == "paper") o.solver.method = ProjectionMethod::kPaper;
    else if (m != "both") return MakeError("--method takes fast, paper or both, not '" + m + "'");
  }
  // Each fast drag step starts where the last one ended (SolverOptions::continue_drags).
  if (a.values.count("no-continue-drags")) o.solver.continue_drags = false;
  return o;
}

// Loads the template and the edit script (when given) before the shape, so that a broken
// script is reported at once instead of after the distance grid is built.
Result<std::unique_ptr<Session>> OpenSession(const Args& a, const SessionOptions& o, std::vector<Edit>* edits) {
  if (!a.values.count("template")) return MakeError("--template is required");
  if (!a.values.count("shape")) return MakeError("--shape is required");
  auto t = LoadTemplate(a.values.at("template"));
  if (!t) return t.error();
  if (a.values.count("edits")) {
    auto e = LoadEditScript(a.values.at("edits"), *t);
    if (!e) return e.error();
    *edits = std::move(*e);
  }
  return Session::Open(std::move(*t), a.values.at("shape"), o);
}

// The session's warnings from the first'th on (an edit can add one, e.g. a shape edit whose own
// field could not be built); returns how many there are now.
size_t PrintWarningsFrom(const Session& s, size_t first) {
  for (size_t k = first; k < s.warnings().size(); ++k) std::fprintf(stderr, "cogform: warning: %s\n", s.warnings()[k].c_str());
  return s.warnings().size();
}

// What opening the session warned of, and which way the shape was put up.
size_t PrintWarnings(const Session& s) {
  const size_t printed = PrintWarningsFrom(s, 0);
  if (!s.shape().up_why.empty()) std::printf("shape: %s\n", s.shape().up_why.c_str());
  return printed;
}

// Ctrl+C asks a fit or an export to stop; an export it then removes what it had staged and leaves the folder as it was.
std::atomic<bool> g_interrupted{false};
void OnInterrupt(int) { g_interrupted = true; }

// A progress line on stderr: a bar that redraws itself on a terminal, a line per step elsewhere.
class ProgressLine {
 public:
  ProgressLine() : tty_(isatty(fileno(stderr))) {}
  bool operator()(const std::string& stage, double fraction) {
    if (g_interrupted) return false;
    if (stage != stage_) {
      if (tty_ && !stage_.empty()) std::fprintf(stderr, "\n");
      stage_ = stage;
      if (!tty_) std::fprintf(stderr, "cogform: %s\n", stage.c_str());
    }
    if (tty_) {
      int filled = static_cast<int>(fraction * 30);
      std::fprintf(stderr, "\r%-40.40s [%-30s] %3d%%", stage.c_str(), std::string(filled, '#').c_str(), static_cast<int>(fraction * 100));
      std::fflush(stderr);
    }
    return true;
  }
  void End() {
    if (tty_ && !stage_.empty()) std::fprintf(stderr, "\n");
    stage_.clear();
  }

 private:
  bool tty_;
  std::string stage_;
};

int Retarget(int argc, char** argv) {
  Args a = ParseArgs(argc, argv, {"template", "shape", "shape-size", "shape-up", "shape-yaw", "offset", "design", "edits", "out", "method", "segmentation",
                                  "fit-seconds", "cache"},
                     {"fractional-teeth", "no-fit", "no-continue-drags"});
  if (!a.error.empty()) return Fail(kBadUsage, a.error + "\n" + kUsage);
  if (!a.values.count("out")) return Fail(kBadUsage, std::string("--out is required\n") + kUsage);
  auto options = SessionOptionsFrom(a);
  if (!options) return Fail(kBadUsage, options.error().message);
  std::vector<Edit> edits;
  if (auto folder = PrepareOutputFolder(a.values.at("out")); !folder) return Fail(kBadInput, folder.error().message);
  auto session = OpenSession(a, *options, &edits);
  if (!session) return Fail(kBadInput, session.error().message);
  const size_t warned = PrintWarnings(**session);
  // With neither drags, a design to continue nor an offset of the user's, the template is placed
  // by the automatic fit.
  const bool fit = !a.values.count("edits") && !a.values.count("design") && !a.values.count("offset") &&
                   !a.values.count("no-fit");
  FitReport fit_report;  // the fit's, when it ran
  if (a.values.count("edits")) {
    auto applied = (*session)->ApplyAll(edits);
    PrintWarningsFrom(**session, warned);
    if (!applied) return Fail(kBadInput, a.values.at("edits") + ": " + applied.error().message);
  } else if (fit) {
    FitOptions fo;
    fo.whole_teeth = !a.values.count("fractional-teeth");
    if (a.values.count("fit-seconds")) {
      char* end = nullptr;
      const std::string& v = a.values.at("fit-seconds");
      fo.seconds = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end || !(fo.seconds > 0))
        return Fail(kBadUsage, "--fit-seconds takes a positive number of seconds, or inf, not '" + v + "'");
    }
    ProgressLine line;
    std::signal(SIGINT, OnInterrupt);
    fo.progress = [&line](const std::string& stage, double fraction) { return line("fit: " + stage, fraction); };
    const auto fit_start = std::chrono::steady_clock::now();
    const double budget = fo.seconds;
    fit_report = (*session)->Fit(fo);
    // --shape-up auto: when the axis with the most room gives no fit, the next ones are tried,
    // within what is left of the one budget (a user waits for the command, not for each axis): a
    // later axis needs a quarter of it still left, and shares what is left with the ones after it.
    const std::vector<char> ranking = (*session)->shape().up_ranking;
    auto left = [&]() {
      return budget - std::chrono::duration<double>(std::chrono::steady_clock::now() - fit_start).count();
    };
    auto fits = [](const FitReport& r) {
      return r.chosen >= 0 && r.attempts[r.chosen].valid && r.attempts[r.chosen].contained && r.motion_clear;
    };
    FitReport last = fit_report;
    char last_up = (*session)->shape().up;
    bool last_printed = false;
    for (size_t k = 1; k < ranking.size() && !fits(fit_report) && !g_interrupted; ++k) {
      line.End();
      std::printf("fit with the file's %c axis up: %s\n", last_up, last.message.c_str());
      last_printed = true;
      if (left() < 0.25 * budget) {
        std::printf("shape: the fit's time (--fit-seconds %g) is spent: the file's other axes are not tried\n", budget);
        break;
      }
      fo.seconds = left() / (ranking.size() - k);
      SessionOptions next = *options;
      next.shape.up = ranking[k];
      auto other = OpenSession(a, next, &edits);
      if (!other) return Fail(kBadInput, other.error().message);
      std::printf("shape: trying the file's %c axis up\n", ranking[k]);
      last = (*other)->Fit(fo), last_up = ranking[k], last_printed = false;
      if (fits(last)) session = std::move(other), fit_report = last;
    }
    if (!fits(fit_report) && ranking.size() > 1) {
      line.End();
      if (!last_printed) std::printf("fit with the file's %c axis up: %s\n", last_up, last.message.c_str());
      std::printf("no up axis tried fits: kept the file's %c axis up\n", (*session)->shape().up);
    }
    std::printf("fit: %d placements screened, %zu solved in %.1f s\n", fit_report.screened, fit_report.attempts.size(), fit_report.seconds);
    for (size_t k = 0; k < fit_report.attempts.size(); ++k) {
      const FitAttempt& t = fit_report.attempts[k];
      std::string margin = "-";
      if (t.margin_mm > -1e299) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "margin %+.3f mm at %s", t.margin_mm, t.worst.c_str());
        margin = buf;
      }
      std::printf("  %s %-56s %4.1f s  %s, %s, %s%s%s\n", static_cast<int>(k) == fit_report.chosen ? "*" : " ",
                  t.placement.Describe().c_str(), t.seconds, t.valid ? "valid" : "not valid",
                  t.contained ? "contained" : "not contained", margin.c_str(), t.note.empty() ? "" : ": ", t.note.c_str());
    }
    std::printf("%s\n", fit_report.message.c_str());
  } else {
    (*session)->Apply({Edit::Kind::kSolve});
  }
  Session& s = **session;
  // Printed gears have whole teeth: a discrete search over the trains, then a re-solve (the fit
  // has rounded already).
  if (!a.values.count("fractional-teeth") && !fit) {
    size_t before = s.log().size();
    s.Apply({Edit::Kind::kRoundTeeth});
    for (size_t k = before; k < s.log().size(); ++k)
      if (s.log()[k].action.rfind("round teeth", 0) == 0) std::printf("%s\n", s.log()[k].report.message.c_str());
  }
  // The motion check `simulate` makes: a pair only the motion brings closer than d_gap is held
  // apart at rest and the design solved again (the fit has done so for what it kept). A design
  // that already fails at rest (off its constraints, not contained) is refused for that, and its
  // motion is not simulated: a repair could not make it valid, and it cost a TAPPING or WIND-UP
  // that did not fit 10 s and more of simulations.
  DesignReport report = MakeDesignReport(s);
  MotionCheck motion;
  if (fit_report.motion) {
    motion = std::move(*fit_report.motion);
  } else if (report.verdict() == DesignVerdict::kValid) {
    motion = s.KeepMotionClear();
    if (!motion.held_apart.empty() || !motion.held_inside.empty()) report = MakeDesignReport(s);
  } else {
    motion.error = "the design is not valid at rest";
  }
  for (auto [pa, pb] : motion.held_apart)
    std::printf("held %s and %s farther apart at rest, %s\n", s.mechanism().components[pa].id.c_str(),
                s.mechanism().components[pb].id.c_str(),
                !motion.simulation || motion.clear() ? "so that their motion clears d_gap"
                                                     : "for their motion; not enough (below)");
  for (int p : motion.held_inside)
    std::printf("held %s deeper inside at rest, %s\n", s.mechanism().components[p].id.c_str(),
                !motion.simulation || motion.clear() ? "so that its motion stays inside the shape"
                                                     : "for its motion; not enough (below)");
  nlohmann::json j = DesignToJson(s, report);
  if (const ShapeSegmentation* seg = s.segmentation())
    for (const auto& p : seg->parts)
      std::printf("part %s: %d faces, held by %zu handles\n", p.name.c_str(), p.faces, p.handles.size());
  std::string path = a.values.at("out") + "/design.json";
  auto written = WriteFileAtomically(path, j.dump(2) + "\n");
  if (!written) return Fail(kBadInput, written.error().message);

  // The paper's counts (Fig. 11): pairwise mechanical constraints, functional constraints and
  // components kept inside the shape; then the residual terms they expand to.
  const DesignCounts& n = report.counts;
  std::printf("%s in %s: %zu components; %d mechanical constraints (%d connections, %d handles held by the pin "
              "through their link end), %d functional, %d containment; %d mechanical and %d functional terms with "
              "the unary ones, %d collision pairs\n",
              s.mechanism().name.c_str(), s.shape().source.c_str(), s.mechanism().components.size(),
              n.connections + n.handles_on_pins, n.connections, n.handles_on_pins, n.functional_specs,
              n.containment_components, n.mechanical_terms, n.functional_terms, n.collision_pairs);
  std::printf("steps: %d drag steps (median %.2f ms, %d rejected), %d releases\n", report.drag_steps.count,
              report.drag_steps.median_ms, report.drag_steps.rejected, report.releases.count);
  std::printf("max hard residual %.3g mm, energy %.4g, containment %s by Embree (min margin %.3f mm at %s)\n",
              report.max_hard_residual, report.energy, report.containment.is_ok ? "ok" : "VIOLATED",
              report.containment.min_margin_mm, report.containment.worst_component.c_str());
  if (report.outside)
    std::printf("outside parts %s by Embree (min margin %.3f mm at %s)\n", report.outside->is_ok ? "clear" : "NOT CLEAR",
                report.outside->min_margin_mm, report.outside->worst_component.c_str());
  for (const auto& [id, v] : report.wheel_speeds) std::printf("  %s rolls %.4f mm per driver radian\n", id.c_str(), v);
  std::printf("wrote %s\n", path.c_str());
  if (report.verdict() != DesignVerdict::kValid) return Fail(kInvalidResult, report.VerdictMessage());
  if (report.parts) std::printf("every component lies inside its part of the shape\n");
  // Whole teeth were asked for (the default) and the search found no valid combination: the
  // design is written, but export refuses it.
  if (motion.simulation && !motion.clear()) return Fail(kInvalidResult, motion.verdict().message + " (cogform simulate shows it)");
  if (!motion.simulation) std::printf("the motion could not be checked: %s\n", motion.error.c_str());
  if (!a.values.count("fractional-teeth") && !HasWholeTeeth(s.mechanism(), s.design()))
    return Fail(kInvalidResult, "no whole numbers of teeth keep this mechanism valid, so the design is written "
                                "but cannot be printed; --fractional-teeth keeps the teeth as solved");
  return 0;
}

// Forward simulation of a design (the template's own state, or --design): writes
// DIR/simulation.json and exits 3 when the motion collides or carries a part out of the shape.
int Simulate(int argc, char** argv) {
  Args a = ParseArgs(argc, argv, {"template", "shape", "shape-size", "shape-up", "shape-yaw", "offset", "design", "samples", "out", "segmentation",
                                  "cache"});
  if (!a.error.empty()) return Fail(kBadUsage, a.error + "\n" + kUsage);
  if (!a.values.count("out")) return Fail(kBadUsage, std::string("--out is required\n") + kUsage);
  auto options = SessionOptionsFrom(a);
  if (!options) return Fail(kBadUsage, options.error().message);
  SimulationOptions sim;
  if (a.values.count("samples")) {
    char* end = nullptr;
    long n = std::strtol(a.values.at("samples").c_str(), &end, 10);
    if (*end || n < 8 || n > 100000) return Fail(kBadUsage, "--samples takes a whole number from 8 to 100000");
    sim.samples = static_cast<int>(n);
  }
  std::vector<Edit> edits;
  if (auto folder = PrepareOutputFolder(a.values.at("out")); !folder) return Fail(kBadInput, folder.error().message);
  auto session = OpenSession(a, *options, &edits);
  if (!session) return Fail(kBadInput, session.error().message);
  Session& s = **session;
  PrintWarnings(s);
  sim.segmentation = s.segmentation();
  auto result = SimulateMechanism(s.mechanism(), s.design(), &s.shape(), sim);
  if (!result) return Fail(kBadInput, result.error().message);
  std::string path = a.values.at("out") + "/simulation.json";
  auto written = WriteFileAtomically(path, SimulationToJson(*result).dump(1) + "\n");
  if (!written) return Fail(kBadInput, written.error().message);
  for (const auto& run : result->runs) {
    int closed = 0;
    for (const auto& t : run.trajectories) closed += t.is_closed;
    std::printf("%s (%s): %zu samples, worst clearance %.3f mm between %s and %s at sample %d (d_gap %.2f mm): %s; "
                "%d of %zu trajectories closed",
                run.component.c_str(), run.role.c_str(), run.inputs.size(), run.worst_clearance_mm, run.worst_a.c_str(),
                run.worst_b.c_str(), run.worst_sample, result->d_gap,
                run.worst_clearance_mm >= result->d_gap ? "collision-free" : "COLLIDES", closed, run.trajectories.size());
    for (const auto& e : run.lockups) std::printf("; LOCK-UP at sample %d: %s", e.sample, e.what.c_str());
    if (!run.branch_changes.empty())
      std::printf("; %zu branch changes (first at sample %d: %s)", run.branch_changes.size(), run.branch_changes[0].sample,
                  run.branch_changes[0].what.c_str());
    if (run.worst_containment_sample >= 0) {
      std::printf("; moved inside parts keep %.3f mm (worst %s at sample %d)", run.worst_containment_margin_mm,
                  run.worst_contained.c_str(), run.worst_containment_sample);
    }
    std::printf("\n");
    for (const auto& m : run.parts) {
      double turn = 0, travel = 0;
      for (size_t i = 0; i < m.rotation.size(); ++i) {
        turn = std::max(turn, Eigen::AngleAxisd(m.rotation[i]).angle() * 180 / M_PI);
        travel = std::max(travel, (m.handle[i] - m.handle_at_design).norm());
      }
      std::printf("  part %s (carried by %s): turns up to %.1f degrees, moves up to %.2f mm; its handles stay within %.2g mm\n",
                  m.part.c_str(), m.carried_by.c_str(), turn, travel, m.handle_spread_mm);
    }
  }
  std::printf("wrote %s\n", path.c_str());
  MotionVerdict verdict = JudgeMotion(*result);
  if (!verdict.clear()) return Fail(kInvalidResult, verdict.message + " (see simulation.json)");
  return 0;
}

int Profile(int argc, char** argv) {
  Args a = ParseArgs(argc, argv, {"template", "shape", "shape-size", "shape-up", "shape-yaw", "offset", "design", "edits",
                                  "method", "segmentation", "json", "cache"},
                     {"no-continue-drags"});
  if (!a.error.empty()) return Fail(kBadUsage, a.error + "\n" + kUsage);
  if (!a.values.count("edits")) return Fail(kBadUsage, std::string("--edits is required\n") + kUsage);
  auto options = SessionOptionsFrom(a);
  if (!options) return Fail(kBadUsage, options.error().message);
  std::string method = a.values.count("method") ? a.values.at("method") : "fast";
  std::vector<Edit> edits;
  auto session = OpenSession(a, *options, &edits);
  if (!session) return Fail(kBadInput, session.error().message);
  Session& s = **session;
  size_t warned = PrintWarnings(s);
  std::vector<ProjectionMethod> methods;
  if (method == "both" || method == "fast") methods.push_back(ProjectionMethod::kFast);
  if (method == "both" || method == "paper") methods.push_back(ProjectionMethod::kPaper);
  Design start = s.initial_design();
  nlohmann::json out = nlohmann::json::object();
  std::map<ProjectionMethod, double> medians;
  for (ProjectionMethod m : methods) {
    // A script's shape edit is of the loaded shape: each method starts from that shape again.
    if (!s.shape_edit().is_identity()) {
      auto unedited = s.EditShape(ShapeEdit{});
      if (!unedited) return Fail(kBadInput, unedited.error().message);
    }
    auto reset = s.Reset(start);
    if (!reset) return Fail(kBadInput, reset.error().message);
    s.solver().set_method(m);
    auto applied = s.ApplyAll(edits);
    warned = PrintWarningsFrom(s, warned);
    if (!applied) return Fail(kBadInput, applied.error().message);
    nlohmann::json drag = StepStatisticsToJson(StatisticsOf(s.log(), "drag"));
    nlohmann::json rel = StepStatisticsToJson(StatisticsOf(s.log(), "release"));
    double max_hard = s.solver().MaxHardResidual();
    ContainmentCheck check = s.VerifyContainment();
    std::printf("%-5s drag step: min %.2f  median %.2f  max %.2f ms over %d steps; %d iterations, %d halvings, %d rejected; "
                "release median %.2f ms; final max hard residual %.3g mm, containment %s (margin %.3f mm)\n",
                ProjectionMethodName(m), drag["min_ms"].get<double>(), drag["median_ms"].get<double>(),
                drag["max_ms"].get<double>(), drag["count"].get<int>(), drag["iterations"].get<int>(),
                drag["halvings"].get<int>(), drag["rejected"].get<int>(), rel["median_ms"].get<double>(), max_hard,
                check.is_ok ? "ok" : "violated", check.min_margin_mm);
    const double solved = drag["median_parts_solved"].get<double>();
    const size_t parts = s.mechanism().components.size();
    if (solved > 0 && solved < parts)
      std::printf("      a drag step solved a median %.0f of the %zu parts, those near the dragged one\n", solved, parts);
    medians[m] = drag["median_ms"].get<double>();
    out[ProjectionMethodName(m)] = {{"drag_steps", drag}, {"releases", rel}, {"max_hard_residual", max_hard},
                                    {"containment_ok", check.is_ok}, {"min_containment_margin", check.min_margin_mm}};
    // A shape edit's time: the edited mesh, its Embree scene and the loaded field read through
    // the edit, and the solve that makes the design valid and contained in it again.
    const StepStatistics shape = StatisticsOf(s.log(), "edit shape");
    if (shape.count > 0) {
      std::printf("      shape edit to a valid state: median %.1f ms over %d edits (%d rejected)\n", shape.median_ms, shape.count,
                  shape.rejected);
      out[ProjectionMethodName(m)]["shape_edits"] = StepStatisticsToJson(shape);
      // The edited mesh's own distance field, built on the side, and the re-solve in it: what
      // each edit cost before it started from the loaded field read through the edit.
      const StepStatistics own = StatisticsOf(s.log(), "exact shape field");
      if (own.count > 0) {
        std::printf("      the edited shape's own distance field and the re-solve in it: median %.1f ms after the edit over %d "
                    "(%d rejected)\n", own.median_ms, own.count, own.rejected);
        out[ProjectionMethodName(m)]["shape_own_fields"] = StepStatisticsToJson(own);
      }
    }
    if (m == ProjectionMethod::kFast) {
      const double limit = s.solver().NewtonLimitMilliseconds();
      std::printf("      Newton limit (one Jacobian and one sparse Cholesky of the hard problem at the final state): %.3f ms; "
                  "the median drag step is %.1fx it\n",
                  limit, medians[m] / limit);
      out["newton_limit_ms"] = limit;
      out["median_step_over_newton_limit"] = medians[m] / limit;
    }
  }
  if (medians.size() == 2 && medians[ProjectionMethod::kFast] > 0) {
    double ratio = medians[ProjectionMethod::kPaper] / medians[ProjectionMethod::kFast];
    std::printf("median drag step ratio paper / fast: %.1fx\n", ratio);
    out["median_ratio_paper_over_fast"] = ratio;
  }
  if (a.values.count("json")) {
    auto w = WriteFileAtomically(a.values.at("json"), out.dump(2) + "\n");
    if (!w) return Fail(kBadInput, w.error().message);
  }
  return 0;
}



// Printable parts of a design (paper Section 7): writes DIR/*.stl, parts.3mf, fabrication.vdb,
// fabrication.json and preview.png, and exits 3 when a check of the exported meshes fails.
int Export(int argc, char** argv) {
  // The export makes and frees grids and meshes of many MB over and over: glibc gives a block
  // that large back to the system at each free and faults it in again at the next allocation
  // (about 300k page faults an export). Blocks up to glibc's largest threshold stay in the heap.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  // From here on Ctrl+C asks the export to stop cleanly.
  std::signal(SIGINT, OnInterrupt);
  auto interrupted = [] { return Fail(130, "export interrupted: " + Progress::CancelledError().message); };
  Args a = ParseArgs(argc, argv, {"template", "shape", "shape-size", "shape-up", "shape-yaw", "offset", "design", "out",
                                  "segmentation", "voxel", "split-plane", "assembly", "chord", "backlash", "cache", "adaptivity"},
                     {"solid"});
  if (!a.error.empty()) return Fail(kBadUsage, a.error + "\n" + kUsage);
  if (!a.values.count("out")) return Fail(kBadUsage, std::string("--out is required\n") + kUsage);
  if (!a.values.count("design")) return Fail(kBadUsage, std::string("--design is required: export a design written by cogform retarget\n") + kUsage);
  auto options = SessionOptionsFrom(a);
  if (!options) return Fail(kBadUsage, options.error().message);
  FabOptions fab;
  auto number = [&](const std::string& key, double* out, double lo, double hi) -> Status {
    if (!a.values.count(key)) return Ok{};
    char* end = nullptr;
    const std::string& text = a.values.at(key);
    double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end || !std::isfinite(v) || v < lo || v > hi)
      return MakeError("--" + key + " takes a number from " + std::to_string(lo) + " to " + std::to_string(hi) + ", not '" + text + "'");
    *out = v;
    return Ok{};
  };
  for (auto [key, out, lo, hi] : {std::tuple{"voxel", &fab.voxel_mm, 0.01, 5.0}, std::tuple{"chord", &fab.chord_tolerance_mm, 0.001, 1.0},
                                  std::tuple{"backlash", &fab.backlash_mm, 0.0, 1.0}, std::tuple{"adaptivity", &fab.adaptivity, 0.0, 1.0}}) {
    auto st = number(key, out, lo, hi);
    if (!st) return Fail(kBadUsage, st.error().message);
  }
  fab.solid = a.values.count("solid") > 0;
  if (a.values.count("split-plane")) {
    auto split = ParseSplitPlane(a.values.at("split-plane"));
    if (!split) return Fail(kBadUsage, split.error().message);
    fab.split = *split;
  }
  if (a.values.count("assembly")) {
    const std::string& m = a.values.at("assembly");
    if (m == "print-in-place") fab.assembly = AssemblyMode::kPrintInPlace;
    else if (m == "separate") fab.assembly = AssemblyMode::kSeparate;
    else return Fail(kBadUsage, "--assembly takes print-in-place or separate, not '" + m + "'");
  }
  fab.cache_dir = CacheDirFrom(a);
  const std::string out = a.values.at("out");
  std::vector<Edit> edits;
  if (auto folder = PrepareOutputFolder(out); !folder) return Fail(kBadInput, folder.error().message);
  auto session = OpenSession(a, *options, &edits);
  if (!session) return Fail(kBadInput, session.error().message);
  Session& s = **session;
  PrintWarnings(s);
  const MechanismTemplate& t = s.mechanism();
  // What the design must be before any grid is built: whole teeth, a voxel the shell can take.
  auto plan = PlanSolids(t, s.design(), fab, t.fabrication.min_gap);
  if (!plan) return Fail(kBadInput, a.values.at("design") + ": " + plan.error().message);
  Box3 box = BoundingBox(s.shape().mesh);
  double h = fab.VoxelFor(box.size().maxCoeff(), t.fabrication.shell_thickness);
  std::vector<std::string> warnings;
  auto valid = fab.Validate(h, t.fabrication.shell_thickness, t.fabrication.min_gap, &warnings);
  if (!valid) return Fail(kBadUsage, valid.error().message);

  if (g_interrupted) return interrupted();
  ProgressLine line;
  Progress progress([&](const std::string& stage, double f) { return line(stage, f); });
  auto start = std::chrono::steady_clock::now();
  FabInput in;
  in.mechanism = &t, in.design = &s.design(), in.shape = &s.shape(), in.segmentation = s.segmentation(), in.options = fab;
  auto made = Fabricate(in, progress);
  if (!made) {
    line.End();
    if (Progress::Cancelled(made.error()) || g_interrupted) return interrupted();
    return Fail(kInvalidResult, "the design cannot be fabricated: " + made.error().message);
  }
  ExportInfo info;
  info.template_file = a.values.at("template"), info.template_name = t.name, info.shape_file = a.values.at("shape");
  info.design_file = a.values.at("design");
  if (a.values.count("segmentation")) info.segmentation_file = a.values.at("segmentation");
  for (const auto& [k, v] : a.values) info.options[k] = v;
  auto write_start = std::chrono::steady_clock::now();
  auto checked = CheckAndWriteFabrication(*made, fab, info, out, progress);
  line.End();
  if (!checked) {
    if (Progress::Cancelled(checked.error()) || g_interrupted) return interrupted();
    return Fail(kBadInput, checked.error().message);
  }
  const FabChecks& checks = *checked;
  double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  double writing = std::chrono::duration<double>(std::chrono::steady_clock::now() - write_start).count();
  for (const auto& w : made->warnings) std::fprintf(stderr, "cogform: warning: %s\n", w.c_str());
  std::printf("%s: %zu parts at a voxel of %.3f mm (d_O %.2f mm, d_gap %.2f mm)\n", t.name.c_str(), made->parts.size(),
              made->voxel_mm, made->d_O, made->d_gap);
  for (size_t p = 0; p < made->parts.size(); ++p) {
    const PartReport& r = checks.parts[p];
    std::printf("  %-24s %8d triangles %10.1f mm^3  %s\n", PartFileName(made->parts[p].name).c_str(), r.triangles, r.volume_mm3,
                r.is_ok() ? "closed, one piece" : "CHECK FAILED");
  }
  for (const auto& n : made->notes) std::printf("  note: %s\n", n.c_str());
  for (const auto& st : made->stages) std::printf("  %-40s %7.2f s\n", st.name.c_str(), st.seconds);
  std::printf("  %-40s %7.2f s\n", "check the meshes and write the files", writing);
  std::printf("  %-40s %7.2f s\n", "total", total);
  for (const auto& w : checks.thin_walls) std::printf("  thin: %s\n", w.c_str());
  std::printf("wrote %s (fabrication.json, parts.3mf, fabrication.vdb, preview.png and one STL per part)\n", out.c_str());
  if (!checks.is_ok()) {
    for (const auto& x : checks.failures) std::fprintf(stderr, "cogform: check failed: %s\n", x.c_str());
    return Fail(kInvalidResult, std::to_string(checks.failures.size()) + " check(s) of the exported meshes failed (see fabrication.json)");
  }
  std::printf("every check passed: %zu parts closed and in one piece, clear of each other by d_gap over %zu poses\n",
              made->parts.size(), checks.poses);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? kBadUsage : 0;
  }
  std::string command = argv[1];
  // `cogform retarget --help`: the usage, as `cogform --help` gives it.
  for (int i = 2; i < argc; ++i)
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
      std::fputs(kUsage, stdout);
      return 0;
    }
  // The readers report bad input by its JSON path; what one of them still lets through must end
  // in a message and an exit code, never in an abort.
  try {
    if (command == "retarget") return Retarget(argc, argv);
    if (command == "profile") return Profile(argc, argv);
    if (command == "simulate") return Simulate(argc, argv);
    if (command == "export") return Export(argc, argv);
    if (command == "catalogue") {
      if (argc > 2) return Fail(kBadUsage, std::string("catalogue takes no options, not '") + argv[2] + "'");
      std::printf("## component types\n\n%s\n## connections\n\n%s", ComponentTableMarkdown().c_str(),
                  ConnectionTableMarkdown().c_str());
      return 0;
    }
  } catch (const nlohmann::json::exception& e) {
    // The readers check every value's type by its JSON path (io/json_field.h): reaching here is a bug.
    return Fail(kBadInput, std::string("internal error reading an input file (") + e.what() +
                               "); please report it with the file, and check the file against templates/FORMAT.md");
  } catch (const std::bad_alloc&) {
    return Fail(kBadInput, "out of memory: an input asks for more than this machine can hold");
  } catch (const std::exception& e) {
    return Fail(kBadInput, std::string("stopped on an unexpected error: ") + e.what());
  }
  return Fail(kBadUsage, "unknown command '" + command + "'\n" + kUsage);
}
