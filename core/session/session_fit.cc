// Session::Fit: the automatic fit of issue 12. One local solve from the template's own start
// misses a shape by 2 mm as surely as by 40; so many placements of the template are screened by
// their containment energy (no solve: milliseconds each), the best of each turn-and-scale are
// solved fully on both cores, and the best valid result is kept.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <tuple>

#include "kinematics/forward_simulation.h"
#include "session/placement.h"
#include "session/session.h"
#include "util/text_format.h"

namespace cogform {
namespace {

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Free scalars held at one of their bounds: what stops a fit, in the template's terms. A size
// (a length, teeth, a module) at its lower bound means the mechanism could shrink no further.
std::string ScalarsAtBounds(const MechanismTemplate& t, const Design& d, bool* size_at_lower_bound) {
  *size_at_lower_bound = false;
  std::string out;
  int named = 0;  // the first four are named; every one counts for the size
  for (size_t i = 0; i < t.components.size(); ++i) {
    const auto& c = t.components[i];
    const auto& info = KindInfo(c.kind);
    for (size_t s = 0; s < info.scalars.size(); ++s) {
      const ScalarBound& b = c.bounds[s];
      if (b.is_fixed()) continue;
      double v = d.parts[i].s[s];
      bool at_hi = b.hi < 1e299 && v >= b.hi - 1e-3 * std::max(1.0, std::abs(b.hi));
      bool at_lo = b.lo > -1e299 && v <= b.lo + 1e-3 * std::max(1.0, std::abs(b.lo));
      if (!at_hi && !at_lo) continue;
      const bool is_module = IsGear(c.kind) && static_cast<int>(s) == slot::kModule;
      if (at_lo && (IsScaledScalar(info.scalars[s]) || is_module)) *size_at_lower_bound = true;
      if (named >= 4) continue;
      out += std::string(named++ ? "; " : "") + c.id + "'s " + info.scalars[s] + " is at its " +
             (at_hi ? "upper" : "lower") + " bound " + Printf("%.4g", at_hi ? b.hi : b.lo) + " (" + c.json_path +
             ".bounds." + info.scalars[s] + ")";
    }
  }
  return out;
}

}  // namespace

FitReport Session::Fit(const FitOptions& options) {
  const double start = Now();
  FitReport report;
  std::atomic<bool> cancelled{false};  // read by both solving threads
  auto progress = [&](const std::string& stage, double fraction) {
    if (cancelled) return false;
    if (options.progress && !options.progress(stage, fraction)) cancelled = true;
    return !cancelled;
  };
  const MechanismTemplate& t = *template_;
  const Design base = initial_;
  const Eigen::Vector3d pivot = PlacementPivot(t, base);
  const std::vector<Placement> placements = CandidatePlacements(t, base, BoundingBox(shape_->mesh));
  report.screened = static_cast<int>(placements.size());

  // 1. Screen: containment energy of each placed template, the best shift per turn, scale and lift.
  //    A small penalty on the scale keeps the template's own size among equals.
  //    Two threads, each keeping the best of every group among the placements it takes (a
  //    placement stops being summed once it is worse than that); merged by energy, then by
  //    screening order, so that the result is the one a single pass over them gives.
  using ScreenKey = std::tuple<double, double, double>;
  auto screen_key = [](const Placement& p) { return std::make_tuple(p.yaw_deg, p.scale, p.lift_mm); };
  std::vector<std::map<ScreenKey, std::pair<FitAttempt, size_t>>> best_per_thread(2);
  std::atomic<size_t> next_screened{0};
  auto screen = [&](int thread) {
    auto& best_of = best_per_thread[thread];
    for (size_t k; !cancelled && (k = next_screened++) < placements.size();) {
      if (thread == 0 && k % 64 == 0 && !progress("screening placements", 0.1 * k / placements.size())) return;
      auto it = best_of.find(screen_key(placements[k]));
      const double limit = it == best_of.end() ? std::numeric_limits<double>::infinity() : it->second.first.screen_energy;
      const double e = solver_->ContainmentEnergyBelow(PlaceDesign(t, base, pivot, placements[k]), limit);
      if (it != best_of.end() && !(e < limit)) continue;
      FitAttempt a;
      a.placement = placements[k];
      a.screen_energy = e;
      best_of[screen_key(a.placement)] = {a, k};
    }
  };
  std::thread screen_helper(screen, 1);
  screen(0);
  screen_helper.join();
  std::map<ScreenKey, std::pair<FitAttempt, size_t>> merged = best_per_thread[0];
  for (const auto& [key, found] : best_per_thread[1]) {
    auto it = merged.find(key);
    const bool better = it == merged.end() || found.first.screen_energy < it->second.first.screen_energy ||
                        (found.first.screen_energy == it->second.first.screen_energy && found.second < it->second.second);
    if (better) merged[key] = found;
  }
  std::map<ScreenKey, FitAttempt> best_of;
  for (const auto& [key, found] : merged) best_of[key] = found.first;
  // The best of each group is also charged for the hard constraints it breaks (1e4 / mm^2): a
  // small mechanism lifted high scores well on containment but its grown wheels overlap.
  std::vector<FitAttempt> ranked;
  for (auto& [key, a] : best_of) {
    double off = solver_->MaxHardResidualAt(PlaceDesign(t, base, pivot, a.placement));
    a.screen_energy += 1e4 * off * off;
    ranked.push_back(a);
  }
  auto screen_rank = [](const FitAttempt& a) {
    return a.screen_energy + 1e-3 * (std::abs(std::log(a.placement.scale)) + a.placement.lift_mm / 100);
  };
  std::stable_sort(ranked.begin(), ranked.end(),
                   [&](const FitAttempt& a, const FitAttempt& b) { return screen_rank(a) < screen_rank(b); });

  // 2. Solve each from where it was placed, two at a time (a solver per attempt; the grid, the
  //    exact shape and the template are only read), best screened first, until options.solved
  //    of them could be projected onto the constraints: one that cannot (grown wheels that
  //    overlap, a train that cannot close) costs a projection only, and the next one is taken.
  //    At most four times options.solved are tried, and none is started past 60 % of the time
  //    budget. Without a budget the work is bounded by counts alone and the same shape always
  //    gets the same fit: the threads take placements in screened order, and only the first
  //    options.solved that projected count (a thread may have solved one more; it is dropped).
  const int quota = std::max(1, options.solved);
  std::vector<Design> solved(ranked.size());
  std::vector<std::unique_ptr<MechanismSolver>> solvers(ranked.size());
  std::vector<char> tried(ranked.size(), 0), could_project(ranked.size(), 0);
  std::atomic<size_t> next{0};
  std::atomic<int> projected_ok{0}, contained_ok{0};
  // With a time budget, three contained attempts end the search: the rest screened worse, and
  // each costs a full solve (WIND-UP: 5 s for one that ends outside the shape). Without one, the
  // counts alone bound it, so that the same shape always gets the same fit.
  const bool timed = std::isfinite(options.seconds);
  std::mutex report_mutex;
  // What an attempt's solver holds now: validity, containment, outside parts, the score.
  auto evaluate = [&](size_t k) {
    FitAttempt& a = ranked[k];
    MechanismSolver& solver = *solvers[k];
    a.valid = solver.MaxHardResidual() <= solver.options().hard_tolerance_mm;
    solved[k] = solver.design();
    a.containment_energy = solver.ContainmentEnergy();
    ContainmentCheck check = CheckInsideAndOutside(t, *shape_, solved[k]);
    a.contained = a.valid && check.is_ok;
    if (a.contained) ++contained_ok;
    a.margin_mm = check.min_margin_mm;
    a.worst = check.worst_component;
    // Contained attempts rank by margin (up to 2 mm counts) and by a scale near the template's
    // own: 2 mm per unit of |ln scale|.
    a.score = std::min(a.margin_mm, 2.0) - 2 * std::abs(std::log(a.placement.scale));
    a.note = a.valid ? "" : "the local solve ended off the constraints";
  };
  auto work = [&]() {
    for (size_t k; (k = next++) < ranked.size();) {
      if (cancelled || projected_ok >= quota || static_cast<int>(k) >= 4 * quota) return;
      if (projected_ok >= 2 && Now() - start > 0.6 * options.seconds) return;
      if (timed && contained_ok >= 3) return;
      FitAttempt& a = ranked[k];
      tried[k] = 1;
      double t0 = Now();
      Design placed = PlaceDesign(t, base, pivot, a.placement);
      auto solver = MechanismSolver::Create(t, placed, shape_->grid.get(), solver_->options(), segmentation());
      // One full solve from far can take seconds (TAPPING in the octopus: 3 to 8 s): it ends
      // where polishing would, with the state it reached (valid: each kept one was projected).
      if (solver && timed) (*solver)->SetSolveDeadline(start + 0.85 * options.seconds);
      if (!solver) {
        a.note = solver.error().message;
      } else if (!(*solver)->Project().accepted()) {
        a.note = "the constraints cannot be met from this placement";
      } else {
        ++projected_ok;
        could_project[k] = 1;
        solvers[k] = std::move(*solver);
        solvers[k]->SolveFully();
        evaluate(k);
      }
      a.seconds = Now() - t0;
      std::lock_guard<std::mutex> lock(report_mutex);
      progress("solving placement " + std::to_string(projected_ok.load()) + " of " + std::to_string(quota) + " (" +
                   a.placement.Describe() + ")",
               0.1 + 0.5 * std::min(1.0, static_cast<double>(projected_ok) / quota));
    }
  };
  std::thread helper(work);
  work();
  helper.join();
  {  // what was tried, up to the quota-th placement that projected, in screened order
    std::vector<FitAttempt> kept;
    std::vector<Design> kept_designs;
    std::vector<std::unique_ptr<MechanismSolver>> kept_solvers;
    int counted = 0;
    for (size_t k = 0; k < ranked.size() && tried[k] && counted < quota; ++k) {
      kept.push_back(ranked[k]), kept_designs.push_back(solved[k]), kept_solvers.push_back(std::move(solvers[k]));
      counted += could_project[k];
    }
    ranked.swap(kept);
    solved.swap(kept_designs);
    solvers.swap(kept_solvers);
  }
  // 2b. One full solve stops after its descent steps; from a placement far from its fit more of
  //     them still gain. The few valid attempts with the lowest containment energy that still
  //     have some get more, while each gains 10 %.
  //     Not when two are contained already: one polished into the shape ends just inside it,
  //     and ranks below them.
  std::vector<size_t> polish;
  int contained = 0;
  for (const auto& a : ranked) contained += a.contained;
  for (size_t k = 0; k < ranked.size() && contained < 2; ++k)
    if (solvers[k] && ranked[k].valid && ranked[k].containment_energy > 1e-12) polish.push_back(k);
  std::stable_sort(polish.begin(), polish.end(),
                   [&](size_t x, size_t y) { return ranked[x].containment_energy < ranked[y].containment_energy; });
  if (polish.size() > static_cast<size_t>(std::max(0, options.polished))) polish.resize(std::max(0, options.polished));
  std::atomic<size_t> next_polish{0};
  auto polish_work = [&]() {
    for (size_t i; (i = next_polish++) < polish.size();) {
      if (cancelled) return;
      size_t k = polish[i];
      double t0 = Now();
      StepReport first;  // the solve of step 2 left it valid with this containment energy
      first.Conclude(StepOutcome::kSolved);
      first.containment_energy = ranked[k].containment_energy;
      solvers[k]->SolveFullyWhileGaining(first, options.max_solves_per_placement - 1,
                                         [&]() { return Now() - start > 0.85 * options.seconds; });
      evaluate(k);
      ranked[k].seconds += Now() - t0;
      std::lock_guard<std::mutex> lock(report_mutex);
      progress("solving on from " + ranked[k].placement.Describe(), 0.6 + 0.2 * (i + 1) / polish.size());
    }
  };
  std::thread polish_helper(polish_work);
  polish_work();
  polish_helper.join();
  solvers.clear();

  // 3. Rank: valid and contained first (by score), then valid ones by containment energy.
  std::vector<size_t> order(ranked.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  auto better = [&](size_t x, size_t y) {
    const FitAttempt &a = ranked[x], &b = ranked[y];
    if (a.valid != b.valid) return a.valid;
    if (a.contained != b.contained) return a.contained;
    if (a.contained) return a.score > b.score;
    return a.containment_energy < b.containment_energy;
  };
  std::stable_sort(order.begin(), order.end(), better);

  // 4. Keep the best; with whole teeth, the first of the contained ones that rounds and stays
  //    contained (at most three are tried: each rounding solves a few times). When none rounds,
  //    the best is kept as solved and the teeth stay fractional (export refuses it and says so).
  // The first contained attempt whose motion collides, as its repair left it (solver, log and
  // check): kept when no later one clears, with no second repair (a TAPPING simulation is 10 s).
  int fallback = -1;
  bool fallback_in_session = false;  // the session holds it still (no later attempt was kept yet)
  std::unique_ptr<MechanismSolver> fallback_solver;
  std::vector<StepRecord> fallback_log;
  std::optional<MotionCheck> fallback_motion;
  ContainmentCheck fallback_check;
  auto keep = [&](size_t k) {
    auto old = ReplaceSolver(solved[k]);
    if (!old) return false;
    if (fallback_in_session) fallback_solver = std::move(old->solver), fallback_log = std::move(old->log);
    fallback_in_session = false;
    StepReport r;
    r.Conclude(StepOutcome::kSolved);
    r.message = "fitted: " + ranked[k].placement.Describe();
    r.max_hard_residual = solver_->MaxHardResidual();
    r.energy = solver_->Energy();
    r.containment_energy = solver_->ContainmentEnergy();
    r.milliseconds = 1000 * ranked[k].seconds;
    Record("fit", r);
    return true;
  };
  // After the first, an attempt is rounded when it is contained, or when it missed by so little
  // that the solve with whole teeth may bring it inside (the only contained one may be the one
  // whose teeth cannot round: DRIVETRAIN in the scorpion at scale 1.15; 0.1 mm short at 1.00).
  constexpr double kNearMissMm = 0.5;
  constexpr double kAfterBudget = 1.05;
  int chosen_index = -1, tries = 0;
  for (size_t k : order) {
    FitAttempt& a = ranked[k];
    const bool near_miss = !a.contained && a.margin_mm >= -kNearMissMm;
    if (!a.valid || !options.whole_teeth || tries >= 3 || (tries > 0 && !a.contained && !near_miss) || cancelled) break;
    // Past the budget only the first is rounded and checked (each check simulates the motion).
    if (tries > 0 && Now() - start > options.seconds) break;
    if (!keep(k)) continue;
    // Rounding and the motion check solve fully several times (TAPPING in the scorpion: 3.4 s
    // for one candidate's teeth): past the budget they end where they got to, as the fit's own
    // solves do, so that the whole fit ends within kAfterBudget times it.
    if (timed) solver_->SetSolveDeadline(start + kAfterBudget * options.seconds);
    ++tries;
    progress("rounding to whole teeth (" + a.placement.Describe() + ")", 0.8 + 0.05 * tries);
    RoundTeeth();
    bool whole = HasWholeTeeth(t, design());
    ContainmentCheck check = CheckInsideAndOutside(t, *shape_, design());
    // The first is kept contained or not (it is the closest); a later one only contained.
    bool ok = whole && solver_->MaxHardResidual() <= solver_->options().hard_tolerance_mm &&
              (check.is_ok || (!a.contained && tries == 1));
    // The motion check simulate makes: a contained result whose drive or steering sweep brings
    // parts closer than d_gap, or locks up, gives way to the next one.
    std::optional<MotionCheck> checked;
    if (ok && check.is_ok) {
      checked = KeepMotionClear(std::max(0.0, options.seconds - (Now() - start)));
      const MotionCheck& motion = *checked;
      if (motion.simulation) {
        a.motion_checked = true;
        a.motion_clear = motion.clear();
        if (!motion.held_apart.empty() || !motion.held_inside.empty())
          check = CheckInsideAndOutside(t, *shape_, design());  // the repair moved it
        for (auto [pa, pb] : motion.held_apart)
          a.note += (a.note.empty() ? "" : "; ") + t.components[pa].id + " and " + t.components[pb].id +
                    " held farther apart at rest for their motion";
        for (int p : motion.held_inside)
          a.note += (a.note.empty() ? "" : "; ") + t.components[p].id + " held deeper inside at rest for its motion";
        if (!a.motion_clear) {
          a.note = motion.verdict().message;
          if (fallback < 0) {
            fallback = static_cast<int>(k), fallback_in_session = true;
            fallback_motion = std::move(checked), fallback_check = check;
          }
          continue;
        }
      }
    }
    if (ok) {
      chosen_index = static_cast<int>(k);
      report.motion = std::move(checked);
      a.note = "kept; its margin is the one with whole teeth" + (a.note.empty() ? "" : "; " + a.note);
      a.margin_mm = check.min_margin_mm;
      a.worst = check.worst_component;
      a.contained = check.is_ok;
      break;
    }
    a.note = !whole       ? "no combination of whole teeth keeps it valid"
             : a.contained ? "with whole teeth it no longer fits inside"
                           : "with whole teeth it does not fit inside either";
  }
  // Nothing clear of its own motion: the first contained one whose motion collides, as it was
  // rounded and repaired, with its check (the CLI reports it without simulating again).
  if (chosen_index < 0 && fallback >= 0) {
    if (!fallback_in_session) solver_ = std::move(fallback_solver), log_ = std::move(fallback_log);
    chosen_index = fallback;
    report.motion = std::move(fallback_motion);
    ranked[fallback].contained = fallback_check.is_ok && HasWholeTeeth(t, design());
    ranked[fallback].margin_mm = fallback_check.min_margin_mm;
    ranked[fallback].worst = fallback_check.worst_component;
  }
  if (chosen_index < 0)
    for (size_t k : order)
      if (ranked[k].valid && keep(k)) {
        chosen_index = static_cast<int>(k);
        break;
      }
  if (chosen_index < 0) Reset(initial_);
  solver_->SetSolveDeadline(std::numeric_limits<double>::infinity());  // edits after the fit take their time

  // 5. The report, in the order the attempts ranked.
  std::vector<FitAttempt> attempts;
  int chosen = -1;
  for (size_t k : order) {
    if (static_cast<int>(k) == chosen_index) chosen = static_cast<int>(attempts.size());
    attempts.push_back(ranked[k]);
  }
  report.attempts = std::move(attempts);
  report.chosen = chosen;
  report.whole_teeth = HasWholeTeeth(t, design());
  if (chosen >= 0) {
    const FitAttempt& a = report.attempts[chosen];
    report.contained = a.contained;
    report.motion_clear = a.motion_checked && a.motion_clear;
    if (a.contained && a.motion_checked && !a.motion_clear) {
      report.message = "fitted at " + a.placement.Describe() + ", but " + a.note +
                       "; no placement tried keeps its motion clear";
      if (report.motion && report.motion->out_of_time)
        report.message += Printf(" (the fit's time, %g s, ran out while it held the parts apart: more time gives the repair more rounds)", options.seconds);
    } else if (a.contained) {
      report.message = "fitted at " + a.placement.Describe() +
                       Printf(": every inside part clears the shell, and every outside part the shape, by %.3f mm or more", a.margin_mm);
    } else {
      const int w = t.IndexOf(a.worst);
      const bool outside = w >= 0 && t.components[w].is_outside;
      report.message = "no placement fits inside the shape; the closest (" + a.placement.Describe() + ") leaves " + a.worst +
                       Printf(" %.1f mm short of clearance", -a.margin_mm) + (outside ? " outside the shape" : "");
      bool smallest = false;
      std::string held = ScalarsAtBounds(t, design(), &smallest);
      if (!held.empty()) report.message += "; held at their bounds: " + held;
      if (smallest) report.message += "; the shape is small for the template's smallest parts: a larger shape gives them room";
    }
  } else {
    report.message = "no placement of the template could be solved onto its constraints in this shape";
  }
  report.cancelled = cancelled;
  if (report.cancelled) report.message += " (cancelled: not every placement was tried)";
  report.seconds = Now() - start;
  progress("done", 1);
  return report;
}

}  // namespace cogform
