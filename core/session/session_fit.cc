// Session::Fit: the automatic fit of issue 12. One local solve from the template's own start
// misses a shape by 2 mm as surely as by 40; so many placements of the template are screened by
// their containment energy (no solve: milliseconds each), the best of each turn-and-scale are
// solved fully on both cores, and the best valid result is kept.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <thread>
#include <tuple>

#include "session/session.h"

namespace cogform {
namespace {

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string Format(const char* fmt, double a, double b = 0) {
  char buf[96];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

// Free scalars held at one of their bounds: what stops a fit, in the template's terms.
std::string ScalarsAtBounds(const MechanismTemplate& t, const Design& d) {
  std::string out;
  int named = 0;
  for (size_t i = 0; i < t.components.size() && named < 4; ++i) {
    const auto& c = t.components[i];
    const auto& info = KindInfo(c.kind);
    for (size_t s = 0; s < info.scalars.size() && named < 4; ++s) {
      const ScalarBound& b = c.bounds[s];
      if (b.is_fixed()) continue;
      double v = d.parts[i].s[s];
      bool at_hi = b.hi < 1e299 && v >= b.hi - 1e-3 * std::max(1.0, std::abs(b.hi));
      bool at_lo = b.lo > -1e299 && v <= b.lo + 1e-3 * std::max(1.0, std::abs(b.lo));
      if (!at_hi && !at_lo) continue;
      out += std::string(named++ ? "; " : "") + c.id + "'s " + info.scalars[s] + " is at its " +
             (at_hi ? "upper" : "lower") + " bound " + Format("%.4g", at_hi ? b.hi : b.lo) + " (" + c.json_path +
             ".bounds." + info.scalars[s] + ")";
    }
  }
  return out;
}

bool HasWholeTeeth(const MechanismTemplate& t, const Design& d) {
  for (size_t i = 0; i < t.components.size(); ++i)
    if (IsGear(t.components[i].kind) && std::abs(d.parts[i].s[slot::kTeeth] - std::round(d.parts[i].s[slot::kTeeth])) > 1e-6)
      return false;
  return true;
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
  auto screen_key = [](const Placement& p) { return std::make_tuple(p.yaw_deg, p.scale, p.lift_mm); };
  std::map<std::tuple<double, double, double>, FitAttempt> best_of;
  for (size_t k = 0; k < placements.size(); ++k) {
    if (k % 64 == 0 && !progress("screening placements", 0.1 * k / placements.size())) break;
    FitAttempt a;
    a.placement = placements[k];
    a.screen_energy = solver_->ContainmentEnergyAt(PlaceDesign(t, base, pivot, placements[k]));
    auto it = best_of.find(screen_key(a.placement));
    if (it == best_of.end() || a.screen_energy < it->second.screen_energy) best_of[screen_key(a.placement)] = a;
  }
  std::vector<FitAttempt> ranked;
  for (auto& [key, a] : best_of) ranked.push_back(a);
  auto screen_rank = [](const FitAttempt& a) {
    return a.screen_energy + 1e-3 * (std::abs(std::log(a.placement.scale)) + a.placement.lift_mm / 100);
  };
  std::stable_sort(ranked.begin(), ranked.end(),
                   [&](const FitAttempt& a, const FitAttempt& b) { return screen_rank(a) < screen_rank(b); });
  if (ranked.size() > static_cast<size_t>(std::max(1, options.solved))) ranked.resize(std::max(1, options.solved));

  // 2. Solve each from where it was placed, two at a time (a solver per attempt; the grid, the
  //    exact shape and the template are only read).
  std::vector<Design> solved(ranked.size());
  std::atomic<size_t> next{0};
  std::atomic<int> done{0};
  std::mutex report_mutex;
  auto work = [&]() {
    for (size_t k; (k = next++) < ranked.size();) {
      if (cancelled) return;
      FitAttempt& a = ranked[k];
      // Past the budget only the first placement of each thread is still solved.
      if (k >= 2 && Now() - start > options.budget_seconds) {
        a.note = "not solved: the fit's time budget was spent";
        continue;
      }
      double t0 = Now();
      Design placed = PlaceDesign(t, base, pivot, a.placement);
      auto solver = MechanismSolver::Create(t, placed, shape_->grid.get(), solver_->options(), segmentation());
      if (!solver) {
        a.note = solver.error().message;
      } else {
        StepReport projected = (*solver)->Project();
        if (!projected.is_accepted) {
          a.note = "the constraints cannot be met from this placement";
        } else {
          // One full solve stops after its descent steps; from a placement far from its fit
          // a second or third one still gains (penguin: containment energy 25000 -> 2400).
          double e = 1e300;
          for (int round = 0; round < options.max_solves_per_placement; ++round) {
            (*solver)->SolveFully();
            double now = (*solver)->ContainmentEnergy();
            if (now <= 1e-12 || now > 0.9 * e || Now() - start > options.budget_seconds) break;
            e = now;
          }
          a.valid = (*solver)->MaxHardResidual() <= (*solver)->options().hard_tolerance_mm;
          solved[k] = (*solver)->design();
          a.containment_energy = (*solver)->ContainmentEnergy();
          ContainmentCheck check = CheckContainment(t, *shape_, solved[k]);
          a.contained = a.valid && check.is_ok;
          a.margin_mm = check.min_margin_mm;
          a.worst = check.worst_component;
          // Contained attempts rank by margin (up to 2 mm counts) and by a scale near the
          // template's own: 2 mm per unit of |ln scale|.
          a.score = std::min(a.margin_mm, 2.0) - 2 * std::abs(std::log(a.placement.scale));
          if (!a.valid) a.note = "the local solve ended off the constraints";
        }
      }
      a.seconds = Now() - t0;
      std::lock_guard<std::mutex> lock(report_mutex);
      ++done;
      progress("solving placement " + std::to_string(done.load()) + " of " + std::to_string(ranked.size()) + " (" +
                   a.placement.Describe() + ")",
               0.1 + 0.7 * done / ranked.size());
    }
  };
  std::thread helper(work);
  work();
  helper.join();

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
  auto keep = [&](size_t k) {
    if (!Reset(solved[k])) return false;
    StepReport r;
    r.is_accepted = true;
    r.message = "fitted: " + ranked[k].placement.Describe();
    r.max_hard_residual = solver_->MaxHardResidual();
    r.energy = solver_->Energy();
    r.containment_energy = solver_->ContainmentEnergy();
    r.milliseconds = 1000 * ranked[k].seconds;
    Record("fit", r);
    return true;
  };
  int chosen_index = -1, tries = 0;
  for (size_t k : order) {
    FitAttempt& a = ranked[k];
    if (!a.valid || !options.whole_teeth || tries >= 3 || (tries > 0 && !a.contained) || cancelled) break;
    if (!keep(k)) continue;
    ++tries;
    progress("rounding to whole teeth (" + a.placement.Describe() + ")", 0.8 + 0.05 * tries);
    RoundTeeth();
    bool whole = HasWholeTeeth(t, design());
    ContainmentCheck check = VerifyContainment();
    if (whole && solver_->MaxHardResidual() <= solver_->options().hard_tolerance_mm && (check.is_ok || !a.contained)) {
      chosen_index = static_cast<int>(k);
      a.note = "kept; its margin is the one with whole teeth";
      a.margin_mm = check.min_margin_mm;
      a.worst = check.worst_component;
      a.contained = check.is_ok;
      break;
    }
    a.note = !whole ? "no combination of whole teeth keeps it valid" : "with whole teeth it no longer fits inside";
  }
  if (chosen_index < 0)
    for (size_t k : order)
      if (ranked[k].valid && keep(k)) {
        chosen_index = static_cast<int>(k);
        break;
      }
  if (chosen_index < 0) Reset(initial_);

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
    if (a.contained) {
      report.message = "fitted at " + a.placement.Describe() + Format(": every inside part clears the shell by %.3f mm or more", a.margin_mm);
    } else {
      report.message = "no placement fits inside the shape; the closest (" + a.placement.Describe() + ") leaves " + a.worst +
                       Format(" %.1f mm short of clearance", -a.margin_mm);
      std::string held = ScalarsAtBounds(t, design());
      if (!held.empty()) report.message += "; held at their bounds: " + held;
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
