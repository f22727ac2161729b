// Session::KeepMotionClear: the solver's collision terms hold parts d_gap apart at rest, but a
// steering sweep or a linkage cycle moves them; the forward simulation measures the motion, and
// a pair it finds too close is held apart at rest by what it lacked, or a part it carries out of
// the shape held deeper inside, then solved again.
#include <algorithm>
#include <chrono>

#include "session/session.h"

namespace cogform {
namespace {

// What a pair whose motion came too close is given beyond what it lacked (mm): the sweep's worst
// pose moves a little when the pair is pushed apart.
constexpr double kMotionMargin = 0.1;
// How far the pair's rest gap widens per projection (mm).
constexpr double kGapStepMm = 1;
constexpr int kRounds = 3;
constexpr int kMoreSolves = 3;

}  // namespace

MotionCheck Session::KeepMotionClear(double seconds) {
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&]() { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  const MechanismTemplate& t = *template_;
  SimulationOptions so;
  so.segmentation = segmentation();
  MotionCheck out;
  auto simulate = [&]() {
    auto sim = SimulateMechanism(t, design(), shape_.get(), so);
    if (sim) {
      out.simulation = std::move(*sim);
    } else {
      out.simulation.reset();
      out.error = sim.error().message;
    }
  };
  simulate();
  // What the worst clearance gained per mm the last round added at rest, for the same pair (or
  // part): a steered wheel's worst pose moves as it is pushed, and the motion gains only part of it.
  int last_a = -1, last_b = -1;
  double last_short = 0, last_added = 0;
  // A collision is mended so, and a part the motion carries out of the shape (it is held deeper
  // at rest); a lock-up or a tear is not.
  auto mendable = [&]() {
    const auto kind = out.verdict().kind;
    return kind == MotionVerdict::Kind::kCollides || kind == MotionVerdict::Kind::kLeavesTheShape;
  };
  for (int round = 0; round < kRounds && out.simulation && mendable(); ++round) {
    // The first round runs even when the fit has used its time, unless its solves could not
    // (a timed fit's deadline, SetSolveDeadline, is past: they would end at once).
    if ((round > 0 && elapsed() > seconds) || solver_->IsPastSolveDeadline()) {
      out.out_of_time = true;
      break;
    }
    const SimulationResult& sim = *out.simulation;
    const bool leaves = out.verdict().kind == MotionVerdict::Kind::kLeavesTheShape;
    int a = -1, b = -1;
    double short_by = 0;
    if (leaves) {  // the part carried farthest out, over every run
      for (const DriverRun& run : sim.runs)
        if (run.worst_containment_sample >= 0 && run.worst_containment_margin_mm < -short_by)
          a = t.IndexOf(run.worst_contained), short_by = -run.worst_containment_margin_mm;
    } else {  // the closest pair, of the run the verdict names
      const DriverRun& run = sim.runs[std::max(0, sim.worst_run)];
      a = t.IndexOf(run.worst_a), b = t.IndexOf(run.worst_b), short_by = sim.d_gap - run.worst_clearance_mm;
    }
    if (a < 0 || !(short_by > 0)) break;
    const Design before = design();
    // The pair's rest clearance grows by what the motion lacked: on top of what it is held to and
    // of what it has beyond that (a wheel steered into another is well clear of it at rest). A
    // part carried out is held deeper by what it lacked, on top of what it is held to.
    const double had = leaves ? solver_->ExtraContainmentClearance(a) : solver_->ExtraCollisionGap(a, b);
    double beyond = 0;
    if (leaves) {  // how deep it is at rest beyond what it is held to (Embree's measure, as the motion's)
      const std::vector<int> only = {a};
      const ContainmentCheck rest = CheckContainment(t, *shape_, design(), &only);
      beyond = std::max(0.0, rest.min_margin_mm - had);
    } else {
      beyond = std::max(0.0, solver_->CollisionSlack(a, b));
    }
    // A part held deeper moves its whole linkage, whose far pose gains about half of it (TAPPING's
    // thumb tip in the hand: 0.36 mm deeper at rest, 0.17 mm over the cycle): the first round
    // counts on half, so that one round is often enough when the fit's time is short.
    double gain = leaves ? 0.5 : 1;
    if (a == last_a && b == last_b && last_added > 0) gain = std::clamp((last_short - short_by) / last_added, 0.25, 1.0);
    const double added = short_by / gain + kMotionMargin;
    if (!(beyond < 1e299)) break;
    last_a = a, last_b = b, last_short = short_by, last_added = added;
    auto hold = [&](double extra) {
      return leaves ? solver_->SetExtraContainmentClearance(a, extra) : solver_->SetExtraCollisionGap(a, b, extra);
    };
    StepReport r;
    if (leaves) {
      // Containment is soft: the full solve below moves the part deeper.
      r.Conclude(hold(had + beyond + added) ? StepOutcome::kProjected : StepOutcome::kRejected);
    } else {
      // The state it had breaks the wider gap: projected onto it, then solved. The gap widens at
      // once, or when that projection stalls, a millimetre at a time, each projected from the
      // last. Each way stalls where the other does not (DRIVETRAIN with a spare motor in front of
      // a wheel: at once in a strained pose of the steering with the motor 10 mm away, by steps
      // in a crawl near a contact's kink with it 14 mm away).
      auto widen = [&](double step) {
        StepReport w;
        w.Conclude(StepOutcome::kProjected);
        for (double gap = had + beyond; w.accepted() && gap < had + beyond + added;) {
          gap = std::min(had + beyond + added, gap + step);
          if (!hold(gap)) {
            w.Conclude(StepOutcome::kRejected, false, "the gap cannot be held");
            break;
          }
          w = solver_->Project();
        }
        return w;
      };
      r = widen(added);
      if (!r.accepted()) {
        solver_->Restore(before);
        r = widen(kGapStepMm);
      }
    }
    // A pair pushed apart pushes others towards the shell: the full solve stops after its
    // descent steps, and a few more (as the fit's polish does) while it still gains and the
    // state is not inside yet (Embree's check, once per state).
    bool inside = false;
    if (r.accepted())
      r = solver_->SolveFullyWhileGaining(solver_->SolveFully(), kMoreSolves, [&]() {
        inside = CheckInsideAndOutside(t, *shape_, design()).is_ok;
        return inside;
      });
    const bool valid = solver_->MaxHardResidual() <= solver_->options().hard_tolerance_mm;
    if (!valid || !inside) {
      hold(had);
      solver_->Restore(before);
      break;
    }
    if (leaves) {
      r.message = t.components[a].id + " held deeper inside for its motion: " + r.message;
      if (std::find(out.held_inside.begin(), out.held_inside.end(), a) == out.held_inside.end()) out.held_inside.push_back(a);
    } else {
      r.message = t.components[a].id + " and " + t.components[b].id + " held apart for their motion: " + r.message;
      if (std::find(out.held_apart.begin(), out.held_apart.end(), std::make_pair(a, b)) == out.held_apart.end())
        out.held_apart.push_back({a, b});
    }
    Record("keep motion clear", r);
    simulate();
  }
  return out;
}

}  // namespace cogform
