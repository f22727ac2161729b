// Session::RoundTeeth: gears are printed with whole teeth at a preferred module. A discrete search
// over every gear whose count is free and not whole, and over the module of every train of meshing
// gears whose module is free and not a preferred one:
// - each train takes the preferred module just below or just above its own (DIN 780);
// - each gear then takes one of the two whole counts around the count that keeps its pitch radius
//   at that module, or the next ones out;
// - every combination is ranked by how far it moves the mechanism (each pitch radius, each mesh's
//   centre distance, each driven wheel's ratio), and the best few re-solve with their modules and
//   counts held (Eq. 7): the one that fits inside the shape first (by the exact check), and has
//   the lower energy then, is kept.
// A combination the functional specs cannot follow (a wheel radius past its bounds) fails to solve
// and loses. Rounding gears one at a time instead would fix the first gear's choice before the
// others are seen.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "constraints/constraint_term.h"
#include "constraints/expand_template.h"
#include "model/gear_module_series.h"
#include "session/session.h"
#include "util/text_format.h"

namespace cogform {
namespace {

std::string Number(double v) { return Printf("%g", v); }

// Gears that mesh (TOUCH), directly or through others, share one module: each gear's train.
std::vector<std::vector<int>> GearTrains(const MechanismTemplate& t) {
  const int n = static_cast<int>(t.components.size());
  std::vector<int> root(n);
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](int i) {
    while (root[i] != i) i = root[i] = root[root[i]];
    return i;
  };
  for (const auto& c : t.connections)
    if (c.type == ConnectionType::kTouch && IsGear(t.components[c.a].kind) && IsGear(t.components[c.b].kind))
      root[find(c.a)] = find(c.b);
  std::vector<std::vector<int>> trains;
  std::vector<int> train_of(n, -1);
  for (int i = 0; i < n; ++i) {
    if (!IsGear(t.components[i].kind)) continue;
    int r = find(i);
    if (train_of[r] < 0) train_of[r] = static_cast<int>(trains.size()), trains.emplace_back();
    trains[train_of[r]].push_back(i);
  }
  return trains;
}

// Steps index through every combination of one choice per list, as an odometer does: false
// when it has come round to the first again.
bool NextCombination(std::vector<size_t>* index, const std::vector<std::vector<double>>& choices) {
  for (size_t k = 0; k < index->size(); ++k) {
    if (++(*index)[k] < choices[k].size()) return true;
    (*index)[k] = 0;
  }
  return false;
}

}  // namespace

void Session::RoundTeeth() {
  const MechanismTemplate& t = *template_;
  const Design before = design();
  const int n = static_cast<int>(t.components.size());
  auto is_free = [&](int i, int s) { return !t.components[i].bounds[s].is_fixed() && !solver_->IsFixed(i, s); };

  // The module choices of every train: a free module that is not preferred takes the nearest
  // preferred ones within the bounds of all its gears.
  const std::vector<std::vector<int>> trains = GearTrains(t);
  std::vector<int> train_of(n, -1);
  std::vector<std::vector<double>> module_choices(trains.size());
  std::vector<char> snaps(trains.size(), 0);
  for (size_t k = 0; k < trains.size(); ++k) {
    const double m = before.parts[trains[k][0]].s[slot::kModule];
    double lo = -1e300, hi = 1e300;
    bool free = true;
    for (int g : trains[k]) {
      train_of[g] = static_cast<int>(k);
      free = free && is_free(g, slot::kModule);
      lo = std::max(lo, t.components[g].bounds[slot::kModule].lo);
      hi = std::min(hi, t.components[g].bounds[slot::kModule].hi);
    }
    module_choices[k] = {m};
    if (!free || IsPreferredGearModule(m)) continue;
    std::vector<double> around = PreferredModulesAround(m, lo, hi);
    if (around.empty()) {
      StepReport r;
      r.message = "no preferred gear module within the bounds [" + Number(lo) + ", " + Number(hi) + "] of " +
                  t.components[trains[k][0]].id + "'s train; its module stays " + Number(m);
      Record("round module", r);
      continue;
    }
    module_choices[k] = around;
    snaps[k] = 1;
  }
  // The gears searched: free teeth that are not whole, or that sit in a train whose module moves.
  std::vector<int> gears;
  for (int i = 0; i < n; ++i) {
    if (!IsGear(t.components[i].kind) || !is_free(i, slot::kTeeth)) continue;
    if (!IsWholeTeeth(before.parts[i].s[slot::kTeeth]) || snaps[train_of[i]]) gears.push_back(i);
  }
  if (gears.empty() && std::none_of(snaps.begin(), snaps.end(), [](char s) { return s; })) return;

  std::vector<std::pair<int, int>> meshes;
  for (const auto& c : t.connections)
    if (c.type == ConnectionType::kTouch && IsGear(t.components[c.a].kind) && IsGear(t.components[c.b].kind))
      meshes.push_back({c.a, c.b});
  std::vector<std::vector<std::pair<int, int>>> wheel_trains;
  for (const auto& f : t.functionals)
    if (f.type == FunctionalType::kEqualLinearSpeed)
      for (int w : f.parts) {
        auto train = FindGearTrain(t, f.driver, w);
        if (train) wheel_trains.push_back(*train);
      }

  struct Candidate {
    std::vector<double> modules;  // per train
    std::vector<double> teeth;    // per searched gear
    double cost;
  };
  std::vector<Candidate> ranked;
  std::string no_teeth;  // a gear with no whole count within its bounds at some module
  // Every module assignment, then every teeth combination at it.
  std::vector<size_t> mi(trains.size(), 0);
  for (bool more_modules = true; more_modules;) {
    std::vector<double> modules(trains.size());
    for (size_t k = 0; k < trains.size(); ++k) modules[k] = module_choices[k][mi[k]];
    std::vector<std::vector<double>> choices;
    for (int g : gears) {
      const ScalarBound& b = t.components[g].bounds[slot::kTeeth];
      // The count that keeps the pitch radius at the new module.
      double z = before.parts[g].s[slot::kTeeth] * before.parts[g].s[slot::kModule] / modules[train_of[g]];
      if (IsWholeTeeth(z)) z = std::round(z);
      double lo = std::max(b.lo, t.fabrication.min_teeth);
      // A count whose pitch radius at this module leaves the radius's bounds cannot be held; nor
      // one that puts it on a bound exactly, where the solver aims kSolverSlack inside.
      const ScalarBound& rb = t.components[g].bounds[slot::kRadius];
      const double half_m = 0.5 * modules[train_of[g]];
      std::vector<double> options;
      for (double v : {std::floor(z), std::ceil(z), std::floor(z) - 1, std::ceil(z) + 1})
        if (v >= lo - 1e-9 && v <= b.hi + 1e-9 && (rb.is_fixed() || (half_m * v >= rb.lo + kSolverSlack && half_m * v <= rb.hi - kSolverSlack)) &&
            std::find(options.begin(), options.end(), v) == options.end())
          options.push_back(v);
      if (options.empty() && no_teeth.empty()) no_teeth = t.components[g].id;
      choices.push_back(options);
    }
    double combos = 1;
    for (const auto& c : choices) combos *= c.size();
    // Beyond a few thousand combinations only the two nearest counts are tried.
    if (combos > 20000)
      for (auto& c : choices) c.resize(std::min<size_t>(c.size(), 2));
    auto module_of = [&](int g) { return modules[train_of[g]]; };
    std::vector<size_t> ti(gears.size(), 0);
    for (bool more = combos > 0; more;) {
      Candidate cand{modules, std::vector<double>(gears.size()), 0};
      for (size_t k = 0; k < gears.size(); ++k) cand.teeth[k] = choices[k][ti[k]];
      auto teeth_of = [&](int g) {
        for (size_t k = 0; k < gears.size(); ++k)
          if (gears[k] == g) return cand.teeth[k];
        return before.parts[g].s[slot::kTeeth];
      };
      auto radius_of = [&](int g) { return 0.5 * module_of(g) * teeth_of(g); };
      // Weights: at a module of 1 mm, a tooth's change costs 1, as a centre distance's 0.5 mm does.
      for (int g : gears) cand.cost += 4 * std::pow(radius_of(g) - before.parts[g].s[slot::kRadius], 2);
      for (auto [a, b] : meshes)
        cand.cost += 4 * std::pow(radius_of(a) + radius_of(b) - before.parts[a].s[slot::kRadius] - before.parts[b].s[slot::kRadius], 2);
      for (const auto& train : wheel_trains) {
        double ratio = 0;
        for (auto [g1, g2] : train)
          ratio += std::log(teeth_of(g1) / teeth_of(g2)) -
                   std::log(before.parts[g1].s[slot::kTeeth] / before.parts[g2].s[slot::kTeeth]);
        cand.cost += 100 * ratio * ratio;
      }
      ranked.push_back(std::move(cand));
      more = NextCombination(&ti, choices);
    }
    more_modules = NextCombination(&mi, module_choices);
  }
  if (ranked.empty()) {
    StepReport r;
    r.message = "no whole number of teeth within its bounds for " + no_teeth;
    Record("round teeth", r);
    return;
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const Candidate& x, const Candidate& y) { return x.cost < y.cost; });

  // Holds a candidate's modules (of the trains that move) and counts, all in one walk.
  auto hold = [&](const Candidate& cand) {
    std::vector<FixedScalar> values;
    for (size_t k = 0; k < trains.size(); ++k)
      if (snaps[k])
        for (int g : trains[k]) values.push_back({g, slot::kModule, cand.modules[k]});
    for (size_t k = 0; k < gears.size(); ++k) values.push_back({gears[k], slot::kTeeth, cand.teeth[k]});
    return solver_->SetScalars(values, true).accepted();
  };
  auto release = [&]() {
    for (size_t k = 0; k < trains.size(); ++k)
      if (snaps[k])
        for (int g : trains[k]) solver_->ReleaseScalar(g, slot::kModule);
    for (int g : gears) solver_->ReleaseScalar(g, slot::kTeeth);
  };
  constexpr size_t kSolved = 6;  // candidates re-solved, best ranked first
  Design best;
  double best_score = 1e300;
  const Candidate* chosen = nullptr;
  size_t tried = 0;
  for (const auto& cand : ranked) {
    // Past the solver's deadline (a timed fit's) no more are tried once one is valid.
    if (tried >= kSolved || (chosen && solver_->IsPastSolveDeadline())) break;
    ++tried;
    solver_->Restore(before);
    if (hold(cand)) {
      StepReport solved = solver_->SolveFully();
      bool ok = solved.accepted() || solver_->MaxHardResidual() <= solver_->options().hard_tolerance_mm;
      // Fitting inside the shape comes first, by the exact check and then by the grid's energy
      // (which can miss by a fraction of a voxel); the user's placements second.
      const bool inside = ok && CheckInsideAndOutside(t, *shape_, design()).is_ok;
      double score = (inside ? 0 : 1e12) + solved.energy + 1e6 * solved.containment_energy;
      if (ok && score < best_score) best_score = score, best = design(), chosen = &cand;
    }
    release();
  }
  solver_->Restore(before);
  if (!chosen) {
    StepReport r;
    r.message = "no combination of whole teeth gives a valid mechanism (tried " + std::to_string(tried) + " of " +
                std::to_string(ranked.size()) + "); the teeth stay fractional and the design cannot be exported";
    Record("round teeth", r);
    return;
  }
  solver_->Restore(best);
  std::string names;
  for (size_t k = 0; k < gears.size(); ++k) {
    solver_->HoldScalar(gears[k], slot::kTeeth);
    names += (k ? ", " : "") + t.components[gears[k]].id + " " + std::to_string(static_cast<int>(chosen->teeth[k]));
  }
  for (size_t k = 0; k < trains.size(); ++k) {
    if (!snaps[k]) continue;
    std::string ids;
    for (int g : trains[k]) {
      solver_->HoldScalar(g, slot::kModule);
      ids += (ids.empty() ? "" : ", ") + t.components[g].id;
    }
    names += (names.empty() ? "" : "; ") + std::string("module ") + Number(chosen->modules[k]) + " mm for " + ids;
  }
  StepReport r = solver_->SolveFully();
  r.message = "whole teeth: " + names + " (" + std::to_string(tried) + " of " + std::to_string(ranked.size()) +
              " combinations solved)";
  Record("round teeth", r);
}

}  // namespace cogform
