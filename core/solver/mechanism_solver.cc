#include "solver/mechanism_solver.h"

#include <ceres/ceres.h>
#include <ceres/gradient_problem.h>
#include <ceres/gradient_problem_solver.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <chrono>
#include <limits>
#include <functional>
#include <map>
#include <optional>
#include <tuple>
#include <unordered_set>

#include "constraints/collision_pair.h"
#include "constraints/expand_template.h"
#include "constraints/proximal_anchor.h"
#include "geometry/sweep_and_prune.h"
#include "solver/unit_axis_manifold.h"

namespace cogform {
namespace {

// What the solver keeps an inside part from the shape's surface: the shell, the printing gap and
// its own safety margin (a part held deeper for its motion gets more on top).
double InsideClearance(const MechanismTemplate& t, const SolverOptions& o) {
  return t.fabrication.shell_thickness + t.fabrication.min_gap + o.containment_safety_mm;
}

double NowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double* BlockPointer(Design* d, const BlockRef& b) {
  auto& p = d->parts[b.component];
  return b.block == Block::kPosition ? p.x : b.block == Block::kAxis ? p.d : p.s;
}
const double* BlockPointer(const Design& d, const BlockRef& b) {
  const auto& p = d.parts[b.component];
  return b.block == Block::kPosition ? p.x : b.block == Block::kAxis ? p.d : p.s;
}

// The residuals of a term's check cost function at state d; empty when it cannot be evaluated.
std::vector<double> CheckResiduals(const ConstraintTerm& t, const Design& d) {
  std::vector<const double*> params;
  for (const auto& b : t.blocks) params.push_back(BlockPointer(d, b));
  std::vector<double> r(t.check->num_residuals());
  if (!t.check->Evaluate(params.data(), r.data(), nullptr)) return {};
  return r;
}

double TermMaxAbs(const ConstraintTerm& t, const Design& d) {
  std::vector<double> r = CheckResiduals(t, d);
  if (r.empty() && t.check->num_residuals() > 0) return 1e300;
  double m = 0;
  for (double v : r) m = std::max(m, std::isfinite(v) ? std::abs(v) : 1e300);
  return m;
}

// Calls visit(term) for terms[i], i in `only`, or for every term when only is null (a scope's
// terms, or the whole mechanism's); stops at the first visit that returns false, and says so.
template <typename Visit>
bool ForEachTerm(const std::vector<ConstraintTerm>& terms, const std::vector<int>* only, Visit visit) {
  if (only) {
    for (int i : *only)
      if (!visit(terms[i])) return false;
  } else {
    for (const ConstraintTerm& t : terms)
      if (!visit(t)) return false;
  }
  return true;
}

double TermSquaredNorm(const ConstraintTerm& t, const Design& d) {
  std::vector<double> r = CheckResiduals(t, d);
  if (r.empty() && t.check->num_residuals() > 0) return 1e300;
  double s = 0;
  for (double v : r) s += v * v;
  return s;
}

bool SameFixed(const std::vector<FixedScalar>& a, const std::vector<FixedScalar>& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](const FixedScalar& x, const FixedScalar& y) {
           return x.component == y.component && x.slot == y.slot && x.value == y.value;
         });
}

bool IsScalarFree(const ComponentSpec& c, int k) {
  return k < static_cast<int>(KindInfo(c.kind).scalars.size()) && !c.bounds[k].is_fixed();
}

// Stops Levenberg-Marquardt as soon as the state is valid: either the cost proves every residual
// is below the tolerance, or the check terms (without the solver's slack) all hold.
class StopWhenFeasible : public ceres::IterationCallback {
 public:
  StopWhenFeasible(double cost, std::function<bool()> is_valid, const SolverOptions& o)
      : cost_(cost), is_valid_(std::move(is_valid)), stall_(o.stall_iterations), stall_share_(o.stall_share),
        stall_cost_(o.stall_cost) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    if (s.cost < cost_) return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    // Check validity once the solver has (nearly) settled: the proximal anchor leaves a small
    // cost even at a valid state, and a check costs about as much as an evaluation.
    bool settled = s.cost < 1e-6 || s.cost_change < 1e-3 * s.cost;
    if (s.step_is_successful && s.iteration > 0 && settled && is_valid_()) return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    // Stalled far from the manifold (SolverOptions::stall_iterations): the caller finds it
    // invalid, as at the iteration cap.
    costs_.push_back(s.cost);
    if (stall_ > 0 && costs_.size() > static_cast<size_t>(stall_)) {
      const double before = costs_[costs_.size() - 1 - stall_];
      if (s.cost > stall_cost_ && s.cost > (1 - stall_share_) * before) return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }
    return ceres::SOLVER_CONTINUE;
  }

 private:
  double cost_;
  std::function<bool()> is_valid_;
  int stall_;
  double stall_share_, stall_cost_;
  std::vector<double> costs_;
};

// Worst first, and by name where two are off by as much.
void SortViolations(std::vector<Violation> bad, std::vector<Violation>* out) {
  std::sort(bad.begin(), bad.end(), [](const Violation& a, const Violation& b) {
    return a.off_by != b.off_by ? a.off_by > b.off_by : a.term > b.term;
  });
  *out = std::move(bad);
}

}  // namespace

std::string Describe(const Violation& v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, " (off by %.3g)", v.off_by);
  return v.term + buf;
}

std::string Describe(const std::vector<Violation>& v, size_t most) {
  std::string out;
  for (size_t i = 0; i < v.size() && i < most; ++i) out += (i ? "; " : "") + Describe(v[i]);
  return out;
}

struct MechanismSolver::Problems {
  static ceres::Problem::Options ProblemOptions() {
    ceres::Problem::Options o;
    o.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    o.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    o.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    o.enable_fast_removal = true;
    return o;
  }
  Problems() : hard(ProblemOptions()), full(ProblemOptions()) {}
  ceres::Problem hard;  // the manifold: hard terms and near collision pairs
  ceres::Problem full;  // Eq. 7 as penalties: weighted hard terms, containment, user terms
  std::unique_ptr<ceres::LossFunction> hard_weight;
  std::vector<std::unique_ptr<ceres::Manifold>> manifolds;
  std::vector<ceres::ResidualBlockId> soft_ids;
  std::vector<std::unique_ptr<ceres::CostFunction>> anchors;
  std::vector<std::array<ceres::CostFunction*, 3>> anchor_of;  // per part: its x, d and s anchors (null: none)
  std::vector<FixedScalar> fixed;  // scalars the user fixed (integer teeth, ...), held in every solve
};

// An unconnected pair that came within reach: its term (check: every sample at the gap it is
// held to; cost: the samples near contact) and what the projection holds of it.
struct MechanismSolver::CollisionSlot {
  ConstraintTerm term;
  bool near = false;            // in the broad phase's near set at near_set_parts_
  std::vector<int> samples;     // samples with residuals
  std::vector<char> held;       // which of them are held at contact
  double extra = 0;             // its gap beyond d_gap (mm), 0 for most
  double worst = 0;             // its worst residual at near_set_parts_ (all samples), when near
  // Every sample's slack and the worst residual as the IsValidNearSet numbered `checked` measured
  // them (current while it is check_.number and check_ holds).
  std::vector<double> checked_slacks;
  double checked_worst = 0;
  long long checked = -1;
  ceres::ResidualBlockId hard_id = nullptr, full_id = nullptr;
};

// The part of a large mechanism that its drag steps solve (SolverOptions::local_drag_min_parts):
// the parts within a few hard terms of the dragged one are free, the rest hold still. Its own
// Ceres problem has the free parts' blocks, the blocks of held parts that its terms read (as
// constants), the hard terms and near pairs that read a free part, and the free parts' anchors.
// A term that reads no free part keeps the value it had at valid_, so the step is judged on the
// scope's terms and the largest residual of the others, found once.
struct MechanismSolver::LocalScope {
  enum Role : char { kHeld = 0, kFree = 1, kRead = 2 };  // kRead: held, and read by a term of the scope
  // A free part may move or grow this much (mm) before the parts near it are looked for again.
  static constexpr double kCandidateMargin = 10;
  explicit LocalScope(int n) : role(n, kHeld), hard(Problems::ProblemOptions()) {}
  bool HasFree(const ConstraintTerm& t) const {
    for (const BlockRef& b : t.blocks)
      if (role[b.component] == kFree) return true;
    return false;
  }
  // A part's three blocks in `hard`: a free part's as the whole problem has them (the dragged
  // part's place and the template's constant blocks stay constant), a held part's constant.
  void AddPart(const Problems& P, Design* work, int part, bool free) {
    ComponentState& state = work->parts[part];
    for (double* block : {state.x, state.d, state.s}) {
      hard.AddParameterBlock(block, block == state.s ? kScalarCount : 3, const_cast<ceres::Manifold*>(P.hard.GetManifold(block)));
      if (!free || P.hard.IsParameterBlockConstant(block)) hard.SetParameterBlockConstant(block);
    }
    if (!free) role[part] = kRead;
  }
  ceres::ResidualBlockId Add(const Problems& P, Design* work, const ConstraintTerm& term) {
    std::vector<double*> blocks;
    for (const BlockRef& b : term.blocks) {
      if (role[b.component] == kHeld) AddPart(P, work, b.component, false);
      blocks.push_back(BlockPointer(work, b));
    }
    return hard.AddResidualBlock(term.cost.get(), nullptr, blocks);
  }
  int dragged = -1;
  std::vector<char> role;              // per part
  std::vector<int> free_parts;
  std::vector<int> hard_terms;         // indices into hard_ that read a free part
  std::vector<int> containment_terms;  // indices into containment_ that read a free part
  std::vector<int> candidates;         // FindScopeCandidates
  std::vector<Eigen::Vector3d> candidate_centre;  // per free part, when the candidates were found
  std::vector<double> candidate_radius;
  double held_worst = 0;               // the largest residual of the hard terms and near pairs held still
  double held_containment = 0;         // the squared norm of the containment terms held still
  std::vector<ComponentState> kept;    // valid_ after the scope's last step: nothing else moved it since
  std::vector<FixedScalar> fixed;      // the fixed scalars it was made with
  ceres::Problem hard;
  std::map<long long, ceres::ResidualBlockId> pair_ids;  // the near pairs' residual blocks in `hard`
};

MechanismSolver::MechanismSolver() : pairs_(std::make_unique<std::map<long long, CollisionSlot>>()) {}
MechanismSolver::~MechanismSolver() = default;

Result<std::unique_ptr<MechanismSolver>> MechanismSolver::Create(const MechanismTemplate& t, const Design& initial,
                                                                 const SdfGrid* grid, const SolverOptions& options,
                                                                 const ShapeSegmentation* segmentation) {
  auto valid = options.Validate();
  if (!valid) return valid.error();
  if (initial.parts.size() != t.components.size())
    return MakeError("the design has " + std::to_string(initial.parts.size()) + " components, the template " +
                     std::to_string(t.components.size()));
  auto hard = ExpandHardConstraints(t);
  if (!hard) return hard.error();
  std::unique_ptr<MechanismSolver> s(new MechanismSolver);
  s->template_ = &t;
  s->grid_ = grid;
  s->options_ = options;
  s->work_ = initial;
  s->valid_ = initial;
  s->hard_ = std::move(*hard);
  if (!options.without_declarations.empty()) {
    const std::unordered_set<std::string> left_out(options.without_declarations.begin(), options.without_declarations.end());
    s->hard_.erase(std::remove_if(s->hard_.begin(), s->hard_.end(),
                                  [&](const ConstraintTerm& term) { return left_out.count(term.json_path) > 0; }),
                   s->hard_.end());
  }
  const int n = static_cast<int>(t.components.size());
  s->samples_ = CollisionSamples(t, initial);
  for (const SampleSet& set : s->samples_) s->reach_.push_back(SampleReachOf(*set));
  s->connected_ = ConnectedSet(t);
  if (!options.only_components.empty()) {
    s->left_out_.assign(n, 1);
    for (int i : options.only_components) {
      if (i < 0 || i >= n) return MakeError("solver: only_components names component " + std::to_string(i) + " of " + std::to_string(n));
      s->left_out_[i] = 0;
    }
    for (int i : options.sizes_only) {
      if (i < 0 || i >= n || s->left_out_[i] == 1)
        return MakeError("solver: sizes_only names component " + std::to_string(i) + ", which is not among only_components");
      s->left_out_[i] = 2;
    }
  }
  auto takes_part = [&](size_t i) { return s->left_out_.empty() || !s->left_out_[i]; };
  auto keeps_sizes = [&](size_t i) { return s->left_out_.empty() || s->left_out_[i] != 1; };
  const double clearance = InsideClearance(t, options);
  if (grid)
    for (size_t i = 0; i < t.components.size(); ++i)
      if (t.components[i].is_inside && takes_part(i))
        s->containment_.push_back(MakeContainmentTerm(t, initial, static_cast<int>(i), grid, clearance,
                                                      options.containment_weight));
  // Parts kept outside: their outer half d_gap clear of the shape, and their free face if they
  // have one (FreeFace), in the same soft energy.
  if (grid)
    for (size_t i = 0; i < t.components.size(); ++i)
      if (t.components[i].is_outside && takes_part(i)) {
        const double clear = t.fabrication.min_gap + options.containment_safety_mm;
        s->containment_.push_back(MakeExclusionTerm(t, initial, static_cast<int>(i), grid, clear, options.containment_weight));
        if (auto face = MakeFreeFaceExclusionTerm(t, initial, static_cast<int>(i), grid, clear, options.containment_weight))
          s->containment_.push_back(std::move(*face));
      }
  if (segmentation && s->left_out_.empty())
    for (auto& term : MakePartContainmentTerms(t, initial, *segmentation, grid, options.containment_safety_mm,
                                               options.containment_weight))
      s->containment_.push_back(std::move(term));

  s->problems_ = std::make_unique<Problems>();
  Problems& P = *s->problems_;
  P.hard_weight = std::make_unique<ceres::ScaledLoss>(nullptr, options.hard_weight, ceres::DO_NOT_TAKE_OWNERSHIP);
  // Parameter blocks, with their manifolds, bounds and constant parts, in both problems.
  for (size_t i = 0; i < t.components.size(); ++i) {
    const auto& c = t.components[i];
    auto& p = s->work_.parts[i];
    std::vector<int> constant;
    for (int k = 0; k < kScalarCount; ++k)
      if (!IsScalarFree(c, k)) constant.push_back(k);
    ceres::Manifold* scalar_manifold = nullptr;
    if (!constant.empty() && constant.size() < kScalarCount) {
      P.manifolds.push_back(std::make_unique<ceres::SubsetManifold>(kScalarCount, constant));
      scalar_manifold = P.manifolds.back().get();
    }
    P.manifolds.emplace_back(UnitAxisPlus::Create());
    ceres::Manifold* sphere = P.manifolds.back().get();
    for (ceres::Problem* problem : {&P.hard, &P.full}) {
      problem->AddParameterBlock(p.x, 3);
      problem->AddParameterBlock(p.d, 3, sphere);
      problem->AddParameterBlock(p.s, kScalarCount, scalar_manifold);
      if (c.kind == ComponentKind::kGroundPlane || !takes_part(i)) {
        problem->SetParameterBlockConstant(p.x);
        problem->SetParameterBlockConstant(p.d);
      }
      if (constant.size() == kScalarCount || !keeps_sizes(i)) problem->SetParameterBlockConstant(p.s);
    }
  }
  // The proximal anchors of the projection problem: every block is pulled weakly to the
  // projection's start, s->anchor_, which ProjectWithCeres refreshes.
  s->anchor_ = s->work_;
  P.anchor_of.assign(t.components.size(), {nullptr, nullptr, nullptr});
  if (options.proximal_weight > 0)
    for (size_t i = 0; i < t.components.size(); ++i) {
      if (t.components[i].kind == ComponentKind::kGroundPlane) continue;
      auto& p = s->work_.parts[i];
      auto& a = s->anchor_.parts[i];
      P.anchors.emplace_back(new ProximalAnchor<3>(a.x, options.proximal_weight));
      P.hard.AddResidualBlock(P.anchor_of[i][0] = P.anchors.back().get(), nullptr, p.x);
      P.anchors.emplace_back(new ProximalAnchor<3>(a.d, options.proximal_weight));
      P.hard.AddResidualBlock(P.anchor_of[i][1] = P.anchors.back().get(), nullptr, p.d);
      if (P.hard.IsParameterBlockConstant(p.s)) continue;
      P.anchors.emplace_back(new ProximalAnchor<kScalarCount>(a.s, options.proximal_weight));
      P.hard.AddResidualBlock(P.anchor_of[i][2] = P.anchors.back().get(), nullptr, p.s);
    }
  for (auto& term : s->hard_) {
    std::vector<double*> blocks;
    for (const auto& b : term.blocks) blocks.push_back(BlockPointer(&s->work_, b));
    P.hard.AddResidualBlock(term.cost.get(), nullptr, blocks);
    P.full.AddResidualBlock(term.cost.get(), P.hard_weight.get(), blocks);
  }
  std::vector<char> passable(n, 1);
  for (int i = 0; i < n; ++i) passable[i] = t.components[i].kind != ComponentKind::kGroundPlane && takes_part(i);
  s->hard_graph_ = PartGraph(n, s->hard_, passable);
  s->RebuildSoftTerms();
  s->UpdateCollisionSet();
  return s;
}

void MechanismSolver::RebuildSoftTerms() {
  EndLocalScope();  // valid_ or the soft terms change: the next drag step makes a scope again
  Problems& P = *problems_;
  for (auto id : P.soft_ids) P.full.RemoveResidualBlock(id);
  P.soft_ids.clear();
  user_terms_.clear();
  for (const auto& u : work_.user) user_terms_.push_back(MakeUserTerm(*template_, u));
  for (auto* terms : {&containment_, &user_terms_})
    for (auto& term : *terms) {
      std::vector<double*> blocks;
      for (const auto& b : term.blocks) blocks.push_back(BlockPointer(&work_, b));
      P.soft_ids.push_back(P.full.AddResidualBlock(term.cost.get(), nullptr, blocks));
    }
}

bool MechanismSolver::IsConnected(int a, int b) const {
  return connected_.Contains(a, b) || (!left_out_.empty() && (left_out_[a] || left_out_[b]));
}

namespace {
long long PairKey(int a, int b, int n) { return static_cast<long long>(std::min(a, b)) * n + std::max(a, b); }
}  // namespace

MechanismSolver::CollisionSlot* MechanismSolver::SlotOf(int a, int b) const {
  if (a == b || IsConnected(a, b)) return nullptr;
  const int n = static_cast<int>(template_->components.size());
  auto [it, is_new] = pairs_->try_emplace(PairKey(a, b, n));
  if (is_new) it->second.term = MakeCollisionTerm(*template_, std::min(a, b), std::max(a, b), samples_);
  return &it->second;
}

const MechanismSolver::CollisionSlot* MechanismSolver::FindSlot(int a, int b) const {
  auto it = pairs_->find(PairKey(a, b, static_cast<int>(template_->components.size())));
  return it == pairs_->end() ? nullptr : &it->second;
}

void MechanismSolver::ForEachPairWithinReach(const Design& d, double margin,
                                             const std::function<void(int, int)>& visit) const {
  const auto& comps = template_->components;
  const int n = static_cast<int>(comps.size());
  // 1e-6 mm against rounding in the bound; a pair farther out than it has every slack >= 0.
  const double gap = template_->fabrication.min_gap + margin + 1e-6;
  std::vector<Eigen::Vector3d> centre(n);
  std::vector<double> reach(n, 0);
  std::vector<int> bounded, unbounded, grounds;
  for (int i = 0; i < n; ++i) {
    centre[i] = d.position(i);
    if (comps[i].kind == ComponentKind::kGroundPlane) {
      grounds.push_back(i);
      continue;
    }
    reach[i] = ReachDistance(comps[i].kind, reach_[i], d.parts[i].s);
    // A part whose place or size is not finite may collide with anything (its residual is 1e300).
    (std::isfinite(reach[i]) && centre[i].allFinite() ? bounded : unbounded).push_back(i);
  }
  auto consider = [&](int a, int b, double distance, double bound) {
    if (IsConnected(a, b)) return;
    if (!(distance >= bound + ExtraCollisionGap(a, b))) visit(std::min(a, b), std::max(a, b));
  };
  for (int g : grounds)
    for (int j = 0; j < n; ++j) {
      if (j == g) continue;
      if (comps[j].kind == ComponentKind::kGroundPlane) {
        if (j > g) consider(g, j, -1, 0);  // no samples to bound: always looked at
        continue;
      }
      consider(g, j, (centre[j] - centre[g]).dot(d.axis(g)), reach[j] + gap);
    }
  SweepAndPrune(bounded, centre, reach, gap + most_extra_,
                [&](int a, int b) { consider(a, b, (centre[a] - centre[b]).norm(), reach[a] + reach[b] + gap); });
  for (size_t u = 0; u < unbounded.size(); ++u) {
    for (int b : bounded) consider(unbounded[u], b, -1, 0);
    for (size_t v = u + 1; v < unbounded.size(); ++v) consider(unbounded[u], unbounded[v], -1, 0);
  }
}

// Broad phase, then a narrow one. Pairs whose bounding spheres are closer than d_gap plus the
// margin are near: they are checked. Of a near pair, only the samples within the margin of
// contact get residuals in the projection (most samples of most pairs are far from contact, and
// every row costs in the normal equations); the check always uses all samples, so a sample left
// out that comes into contact makes the check fail and the next round takes it in.
void MechanismSolver::UpdateCollisionSet() {
  // The set depends on the state and on which part is dragged (it holds that part's contacts).
  if (near_set_pinned_ == pinned_ && SameStates(near_set_parts_, work_.parts)) return;
  near_set_parts_ = work_.parts;
  near_set_pinned_ = pinned_;
  Problems& P = *problems_;
  const auto& comps = template_->components;
  const double margin = options_.broad_phase_margin_mm;
  const int n = static_cast<int>(comps.size());
  std::vector<Eigen::Vector3d> centre;
  std::vector<double> radius;
  ProxyBalls(work_, &centre, &radius);
  // With a scope, only pairs with a free part can have changed: the others keep their slots.
  LocalScope* scope = scope_.get();
  auto in_step = [&](int a, int b) { return !scope || scope->role[a] == LocalScope::kFree || scope->role[b] == LocalScope::kFree; };
  if (scope)
    for (size_t k = 0; k < scope->free_parts.size(); ++k) {
      const int p = scope->free_parts[k];
      const double moved = (centre[p] - scope->candidate_centre[k]).norm() + radius[p] - scope->candidate_radius[k];
      if (!(moved < 0.5 * LocalScope::kCandidateMargin)) {
        FindScopeCandidates(centre, radius);
        break;
      }
    }
  std::vector<int> parts, grounds;
  for (int i = 0; i < n; ++i)
    if (comps[i].kind == ComponentKind::kGroundPlane) grounds.push_back(i);
    else if (!scope) parts.push_back(i);
  if (scope)
    for (int i : scope->candidates)
      if (comps[i].kind != ComponentKind::kGroundPlane) parts.push_back(i);
  // A pair held apart beyond d_gap is near that much farther out.
  const double reach = template_->fabrication.min_gap + margin;
  for (auto& [key, slot] : *pairs_)
    if (in_step(slot.term.components[0], slot.term.components[1])) slot.near = false;
  auto mark = [&](int a, int b, double distance, double bound) {
    if (IsConnected(a, b) || !in_step(a, b)) return;
    if (distance < bound + ExtraCollisionGap(a, b)) SlotOf(a, b)->near = true;
  };
  auto mark_ground = [&](int g, int j) {
    if (j != g) mark(g, j, (centre[j] - work_.position(g)).dot(work_.axis(g)), radius[j] + reach);
  };
  for (int g : grounds)
    if (scope)
      for (int j : scope->free_parts) mark_ground(g, j);
    else
      for (int j = 0; j < n; ++j) mark_ground(g, j);
  SweepAndPrune(parts, centre, radius, reach + most_extra_,
                [&](int a, int b) { mark(a, b, (centre[a] - centre[b]).norm(), radius[a] + radius[b] + reach); });
  std::vector<int> wanted;
  std::vector<char> held;
  const bool checked = HasValidNearSetCheckAtWork();
  for (auto& [key, slot] : *pairs_) {
    ConstraintTerm& term = slot.term;
    const int a = term.components[0], b = term.components[1];
    if (!in_step(a, b)) continue;
    wanted.clear();
    held.clear();
    slot.worst = 0;
    if (slot.near) {
      const bool is_dragged_pair = pinned_ >= 0 && (a == pinned_ || b == pinned_);
      const bool was_checked = checked && slot.checked == check_.number;
      slot.worst = was_checked ? slot.checked_worst : CollisionResidual(a, b, work_);  // and the slacks, in slack_scratch_
      const std::vector<double>& slacks = was_checked ? slot.checked_slacks : slack_scratch_;
      for (size_t i = 0; i < slacks.size(); ++i) {
        double slack = slacks[i];
        if (slack >= margin) continue;
        wanted.push_back(static_cast<int>(i));
        // The dragged part pushed into it: held for this projection (CollisionPair::holds).
        held.push_back(slack < 0 && is_dragged_pair);
      }
    }
    if (wanted == slot.samples && held == slot.held) continue;
    if (slot.hard_id) {
      P.hard.RemoveResidualBlock(slot.hard_id);
      P.full.RemoveResidualBlock(slot.full_id);
      slot.hard_id = slot.full_id = nullptr;
    }
    if (scope) {
      auto it = scope->pair_ids.find(key);
      if (it != scope->pair_ids.end()) scope->hard.RemoveResidualBlock(it->second), scope->pair_ids.erase(it);
    }
    slot.samples = wanted;
    slot.held = held;
    if (wanted.empty()) continue;
    const auto& check = static_cast<const SampleHingeCost<CollisionPair>&>(*term.check).functor();
    CollisionPair subset = check.Subset(wanted, held);
    subset.gap += kSolverSlack;
    term.cost.reset(CollisionPair::Create(std::move(subset)));
    std::vector<double*> blocks;
    for (const auto& bl : term.blocks) blocks.push_back(BlockPointer(&work_, bl));
    slot.hard_id = P.hard.AddResidualBlock(term.cost.get(), nullptr, blocks);
    slot.full_id = P.full.AddResidualBlock(term.cost.get(), P.hard_weight.get(), blocks);
    if (scope) scope->pair_ids[key] = scope->Add(P, &work_, term);
  }
}

void MechanismSolver::ProxyBalls(const Design& d, std::vector<Eigen::Vector3d>* centre, std::vector<double>* radius) const {
  const auto& comps = template_->components;
  centre->resize(comps.size());
  radius->resize(comps.size());
  for (size_t i = 0; i < comps.size(); ++i) {
    double r, h;
    ProxyDimensions(comps[i].kind, d.parts[i].s, &r, &h);
    (*centre)[i] = d.position(static_cast<int>(i));
    (*radius)[i] = std::sqrt(r * r + h * h);
  }
}

bool MechanismSolver::BeginLocalScope(int component) {
  const int n = static_cast<int>(template_->components.size());
  if (scope_ && scope_->dragged == component && SameStates(scope_->kept, valid_.parts) && SameFixed(scope_->fixed, problems_->fixed))
    return true;
  EndLocalScope();
  if (options_.method != ProjectionMethod::kFast || options_.local_drag_min_parts == 0 || n < options_.local_drag_min_parts)
    return false;
  const std::vector<int> region = hard_graph_.Within(component, options_.local_drag_hops);
  if (region.size() >= static_cast<size_t>(n)) return false;  // nothing would be held still
  // The terms and pairs held still are judged at valid_, with the near set found there.
  work_.parts = valid_.parts;
  if (!SameStates(near_set_parts_, work_.parts)) UpdateCollisionSet();
  auto scope = std::make_unique<LocalScope>(n);
  scope->dragged = component;
  scope->fixed = problems_->fixed;
  scope->kept = valid_.parts;
  const auto& comps = template_->components;
  auto is_movable = [&](int p) { return comps[p].kind != ComponentKind::kGroundPlane && (left_out_.empty() || !left_out_[p]); };
  auto make_free = [&](int p) {
    if (scope->role[p] == LocalScope::kFree || !is_movable(p)) return;
    scope->role[p] = LocalScope::kFree;
    scope->free_parts.push_back(p);
  };
  for (int p : region) make_free(p);
  // A push passes on through contact: the parts near a free one (its near pairs at valid_) are free too.
  std::vector<int> touching;
  for (const auto& [key, slot] : *pairs_) {
    if (!slot.near) continue;
    const int a = slot.term.components[0], b = slot.term.components[1];
    if (scope->role[a] == LocalScope::kFree) touching.push_back(b);
    if (scope->role[b] == LocalScope::kFree) touching.push_back(a);
  }
  for (int p : touching) make_free(p);
  if (scope->free_parts.size() >= static_cast<size_t>(n)) return false;
  Problems& P = *problems_;
  for (int p : scope->free_parts) scope->AddPart(P, &work_, p, true);
  std::vector<char> taken(hard_.size(), 0);
  for (int p : scope->free_parts)
    for (int t : hard_graph_.TermsOf(p))
      if (!taken[t]) taken[t] = 1, scope->hard_terms.push_back(t);
  std::sort(scope->hard_terms.begin(), scope->hard_terms.end());  // in the whole problem's order
  for (size_t t = 0; t < hard_.size(); ++t)
    if (!taken[t]) scope->held_worst = std::max(scope->held_worst, TermMaxAbs(hard_[t], valid_));
  for (int t : scope->hard_terms) scope->Add(P, &work_, hard_[t]);
  for (int p : scope->free_parts) {
    ComponentState& state = work_.parts[p];
    double* blocks[3] = {state.x, state.d, state.s};
    for (int k = 0; k < 3; ++k)
      if (P.anchor_of[p][k]) scope->hard.AddResidualBlock(P.anchor_of[p][k], nullptr, blocks[k]);
  }
  for (const auto& [key, slot] : *pairs_) {
    if (!scope->HasFree(slot.term)) {
      if (slot.near) scope->held_worst = std::max(scope->held_worst, slot.worst);
    } else if (slot.hard_id) {
      scope->pair_ids[key] = scope->Add(P, &work_, slot.term);
    }
  }
  for (size_t t = 0; t < containment_.size(); ++t)
    if (scope->HasFree(containment_[t])) scope->containment_terms.push_back(static_cast<int>(t));
    else scope->held_containment += TermSquaredNorm(containment_[t], valid_);
  // What is held still must already be valid; a state that is not is solved whole.
  if (!(scope->held_worst <= options_.hard_tolerance_mm)) return false;
  scope_ = std::move(scope);
  check_.holds = false;  // it measured the whole mechanism's terms
  std::vector<Eigen::Vector3d> centre;
  std::vector<double> radius;
  ProxyBalls(work_, &centre, &radius);
  FindScopeCandidates(centre, radius);
  near_set_pinned_ = -2;  // found again with the scope: the dragged part's contacts are held
  return true;
}

void MechanismSolver::EndLocalScope() {
  if (!scope_) return;
  check_.holds = false;  // it measured the scope's terms
  scope_.reset();
  // The scope's broad phase looked at its own pairs only: the next whole one looks at all.
  near_set_parts_.clear();
  last_projection_parts_.clear();
}

void MechanismSolver::FindScopeCandidates(const std::vector<Eigen::Vector3d>& centre, const std::vector<double>& radius) {
  LocalScope& scope = *scope_;
  const auto& comps = template_->components;
  std::vector<int> parts;
  for (size_t i = 0; i < comps.size(); ++i)
    if (comps[i].kind != ComponentKind::kGroundPlane) parts.push_back(static_cast<int>(i));
  const double gap = template_->fabrication.min_gap + options_.broad_phase_margin_mm + most_extra_ + LocalScope::kCandidateMargin;
  std::vector<char> is_candidate(comps.size(), 0);
  for (int p : scope.free_parts) is_candidate[p] = 1;
  SweepAndPrune(parts, centre, radius, gap, [&](int a, int b) {
    if (scope.role[a] != LocalScope::kFree && scope.role[b] != LocalScope::kFree) return;
    if ((centre[a] - centre[b]).norm() < radius[a] + radius[b] + gap) is_candidate[a] = is_candidate[b] = 1;
  });
  scope.candidates.clear();
  for (size_t i = 0; i < comps.size(); ++i)
    if (is_candidate[i]) scope.candidates.push_back(static_cast<int>(i));
  scope.candidate_centre.clear();
  scope.candidate_radius.clear();
  for (int p : scope.free_parts) scope.candidate_centre.push_back(centre[p]), scope.candidate_radius.push_back(radius[p]);
}

double MechanismSolver::StepContainmentEnergy(const Design& d) const {
  if (!scope_) return ContainmentEnergy(d);
  double e = scope_->held_containment;
  ForEachTerm(containment_, &scope_->containment_terms, [&](const ConstraintTerm& t) { return (e += TermSquaredNorm(t, d)), true; });
  return e / options_.containment_weight;
}

bool MechanismSolver::SetExtraCollisionGap(int a, int b, double extra_mm) {
  const int n = static_cast<int>(template_->components.size());
  if (a < 0 || b < 0 || a >= n || b >= n || !(extra_mm >= 0) || !std::isfinite(extra_mm)) return false;
  EndLocalScope();
  CollisionSlot* slot = SlotOf(a, b);
  if (!slot) return false;
  ConstraintTerm& term = slot->term;
  CollisionPair wider = static_cast<const SampleHingeCost<CollisionPair>&>(*term.check).functor();
  wider.gap = template_->fabrication.min_gap + extra_mm;
  term.check.reset(CollisionPair::Create(std::move(wider)));
  slot->extra = extra_mm;
  check_.holds = false;  // it measured the old gap
  most_extra_ = 0;
  for (const auto& [key, other] : *pairs_) most_extra_ = std::max(most_extra_, other.extra);
  // The near set and the last projection were found with the old gap: both are found again
  // (no sample list equals {-1}, so the pair's residual block is rebuilt).
  slot->samples = {-1};
  near_set_parts_.clear();
  last_projection_parts_.clear();
  UpdateCollisionSet();
  return true;
}

bool MechanismSolver::SetExtraContainmentClearance(int component, double extra_mm) {
  if (!grid_ || component < 0 || component >= static_cast<int>(template_->components.size()) || !(extra_mm >= 0) ||
      !std::isfinite(extra_mm))
    return false;
  for (auto& term : containment_) {
    if (term.functor != "containment" || term.components[0] != component) continue;
    ConstraintTerm deeper = MakeContainmentTerm(*template_, work_, component, grid_,
                                                InsideClearance(*template_, options_) + extra_mm, options_.containment_weight);
    std::swap(term, deeper);  // the old term outlives the problem's residual block of it
    RebuildSoftTerms();
    containment_extra_.resize(template_->components.size(), 0);
    containment_extra_[component] = extra_mm;
    return true;
  }
  return false;
}

double MechanismSolver::ExtraContainmentClearance(int component) const {
  return component >= 0 && component < static_cast<int>(containment_extra_.size()) ? containment_extra_[component] : 0;
}

double MechanismSolver::ExtraCollisionGap(int a, int b) const {
  const int n = static_cast<int>(template_->components.size());
  if (a < 0 || b < 0 || a >= n || b >= n) return 0;
  const CollisionSlot* slot = FindSlot(a, b);
  return slot ? slot->extra : 0;
}

namespace {

// The projection's Ceres options, shared by the projection and by the Newton limit's measure.
ceres::Solver::Options ProjectionSolverOptions(int max_iterations) {
  ceres::Solver::Options o;
  o.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  // Dogleg, measured on the DRIVETRAIN car script (28 drag steps, with the proximal anchor):
  // 337 iterations in all and a 5.4 ms median step, against 2957 iterations and 46 ms for
  // Levenberg-Marquardt, which crawled along the kinks of active hinges (bounds, spans, contacts).
  o.trust_region_strategy_type = ceres::DOGLEG;
  o.max_num_iterations = max_iterations;
  // A projection starts near the manifold: a huge first trust region only sends the solver far
  // away into other collision contacts before it shrinks back.
  o.initial_trust_region_radius = 1.0;
  // The anchored optimum has a small non-zero cost: stop there and let the next round (anchored
  // at that point, so nearly free) take the residuals to zero.
  o.function_tolerance = 1e-5;
  o.gradient_tolerance = 1e-16;
  o.parameter_tolerance = 1e-14;
  o.num_threads = 1;
  o.logging_type = ceres::SILENT;
  return o;
}

}  // namespace

double MechanismSolver::NewtonLimitMilliseconds() {
  EndLocalScope();  // measured on the whole problem
  work_.parts = valid_.parts;
  UpdateCollisionSet();
  anchor_.parts = work_.parts;
  // The projection's own solver, made to iterate at the valid state (no tolerance stops it), and
  // its own clocks: what one Jacobian evaluation and one linear solve (the sparse Cholesky of the
  // normal equations, its symbolic analysis reused as between iterations) cost inside it.
  ceres::Solver::Options o = ProjectionSolverOptions(6);
  o.function_tolerance = 0;
  o.gradient_tolerance = 0;
  o.parameter_tolerance = 0;
  ceres::Solver::Summary summary;
  ceres::Solve(o, &problems_->hard, &summary);
  work_.parts = valid_.parts;
  anchor_.parts = work_.parts;
  if (summary.num_jacobian_evaluations <= 0 || summary.num_linear_solves <= 0) return 0;
  return 1e3 * (summary.jacobian_evaluation_time_in_seconds / summary.num_jacobian_evaluations +
                summary.linear_solver_time_in_seconds / summary.num_linear_solves);
}

bool MechanismSolver::IsPastSolveDeadline() const { return NowSeconds() > solve_deadline_; }

int MechanismSolver::active_collision_pairs() const {
  int n = 0;
  for (const auto& [key, slot] : *pairs_) n += static_cast<int>(slot.samples.size());
  return n;  // samples with residuals: it grows when new contacts come near
}

void MechanismSolver::Pin(int component, bool pinned) {
  EndLocalScope();  // the scope's problem has the pin it was made with
  if (component < 0) return;
  double* x = work_.parts[component].x;
  for (ceres::Problem* p : {&problems_->hard, &problems_->full}) {
    if (pinned) p->SetParameterBlockConstant(x);
    else p->SetParameterBlockVariable(x);
  }
  pinned_ = pinned ? component : -1;
}

int MechanismSolver::ProjectWithCeres(int max_iterations) {
  anchor_.parts = work_.parts;
  ceres::Solver::Options o = ProjectionSolverOptions(max_iterations);
  if (std::getenv("COGFORM_TRACE")) o.minimizer_progress_to_stdout = true, o.logging_type = ceres::PER_MINIMIZER_ITERATION;
  double tol = 0.1 * options_.hard_tolerance_mm;
  StopWhenFeasible stop(0.5 * tol * tol, [this] { return IsValidNearSet(); }, options_);
  o.callbacks.push_back(&stop);
  o.update_state_every_iteration = true;
  ceres::Solver::Summary summary;
  ceres::Solve(o, scope_ ? &scope_->hard : &problems_->hard, &summary);
  if (std::getenv("COGFORM_DEBUG")) {
    std::fprintf(stderr, "projection: %s\n", summary.BriefReport().c_str());
    auto show = [&](const ConstraintTerm& t) {
      double m = TermMaxAbs(t, work_);
      if (m > 1e-7) std::fprintf(stderr, "   %-60s %.3g\n", t.name.c_str(), m);
    };
    for (const auto& t : hard_) show(t);
    for (const auto& [key, slot] : *pairs_) show(slot.term);
  }
  return static_cast<int>(summary.iterations.size());
}

// The paper's projection: BFGS on the squared norm of the hard residuals (the norm itself of
// Eq. 8 has no gradient at its minimiser). Axes are ambient here and kept unit by a penalty,
// since BFGS knows no manifolds; bounds are hinge terms among the hard terms already.
int MechanismSolver::ProjectWithBfgs() {
  struct Entry {
    int component;
    Block block;
    int index;
  };
  std::vector<Entry> free;
  const auto& comps = template_->components;
  for (size_t i = 0; i < comps.size(); ++i) {
    int c = static_cast<int>(i);
    if (comps[i].kind == ComponentKind::kGroundPlane) continue;
    if (c != pinned_)
      for (int k = 0; k < 3; ++k) free.push_back({c, Block::kPosition, k});
    for (int k = 0; k < 3; ++k) free.push_back({c, Block::kAxis, k});
    for (int k = 0; k < kScalarCount; ++k)
      if (IsScalarFree(comps[i], k) && !IsFixed(c, k)) free.push_back({c, Block::kScalars, k});
  }
  std::vector<const ConstraintTerm*> terms;
  for (const auto& t : hard_) terms.push_back(&t);
  for (const auto& [key, slot] : *pairs_)
    if (!slot.samples.empty()) terms.push_back(&slot.term);

  class Objective : public ceres::FirstOrderFunction {
   public:
    Objective(MechanismSolver* s, std::vector<Entry> free, std::vector<const ConstraintTerm*> terms)
        : s_(s), free_(std::move(free)), terms_(std::move(terms)), scratch_(s->work_) {
      for (size_t i = 0; i < free_.size(); ++i) index_[Key(free_[i].component, free_[i].block, free_[i].index)] = static_cast<int>(i);
    }
    int NumParameters() const override { return static_cast<int>(free_.size()); }
    bool Evaluate(const double* p, double* cost, double* gradient) const override {
      for (size_t i = 0; i < free_.size(); ++i) BlockPointer(&scratch_, {free_[i].component, free_[i].block})[free_[i].index] = p[i];
      *cost = 0;
      if (gradient) std::fill(gradient, gradient + free_.size(), 0.0);
      std::vector<double> r, jac;
      for (const ConstraintTerm* t : terms_) {
        int m = t->cost->num_residuals();
        r.assign(m, 0);
        std::vector<const double*> params;
        std::vector<std::vector<double>> jacobians(t->blocks.size());
        std::vector<double*> jac_ptrs;
        for (size_t b = 0; b < t->blocks.size(); ++b) {
          params.push_back(BlockPointer(scratch_, t->blocks[b]));
          jacobians[b].assign(m * t->cost->parameter_block_sizes()[b], 0);
          jac_ptrs.push_back(jacobians[b].data());
        }
        if (!t->cost->Evaluate(params.data(), r.data(), gradient ? jac_ptrs.data() : nullptr)) return false;
        for (double v : r) *cost += 0.5 * v * v;
        if (!gradient) continue;
        for (size_t b = 0; b < t->blocks.size(); ++b) {
          int size = t->cost->parameter_block_sizes()[b];
          for (int k = 0; k < size; ++k) {
            auto it = index_.find(Key(t->blocks[b].component, t->blocks[b].block, k));
            if (it == index_.end()) continue;
            double g = 0;
            for (int row = 0; row < m; ++row) g += jacobians[b][row * size + k] * r[row];
            gradient[it->second] += g;
          }
        }
      }
      const auto& comps = s_->template_->components;
      for (size_t i = 0; i < comps.size(); ++i) {
        const double* d = scratch_.parts[i].d;
        double e = d[0] * d[0] + d[1] * d[1] + d[2] * d[2] - 1;
        *cost += 0.5 * e * e;
        for (int k = 0; k < 3 && gradient; ++k) {
          auto it = index_.find(Key(static_cast<int>(i), Block::kAxis, k));
          if (it != index_.end()) gradient[it->second] += e * 2 * d[k];
        }
      }
      return true;
    }

   private:
    static long Key(int c, Block b, int k) { return (static_cast<long>(c) * 3 + static_cast<int>(b)) * 8 + k; }
    MechanismSolver* s_;
    std::vector<Entry> free_;
    std::vector<const ConstraintTerm*> terms_;
    mutable Design scratch_;
    std::map<long, int> index_;
  };

  std::vector<double> p(free.size());
  for (size_t i = 0; i < free.size(); ++i) p[i] = BlockPointer(&work_, {free[i].component, free[i].block})[free[i].index];
  ceres::GradientProblem problem(new Objective(this, free, terms));
  ceres::GradientProblemSolver::Options o;
  o.line_search_direction_type = ceres::BFGS;
  o.max_num_iterations = options_.max_iterations * 5;
  o.function_tolerance = 1e-16;
  o.gradient_tolerance = 1e-14;
  o.parameter_tolerance = 1e-16;
  o.logging_type = ceres::SILENT;
  ceres::GradientProblemSolver::Summary summary;
  ceres::Solve(o, problem, p.data(), &summary);
  for (size_t i = 0; i < free.size(); ++i) BlockPointer(&work_, {free[i].component, free[i].block})[free[i].index] = p[i];
  for (auto& part : work_.parts) {
    double n = std::sqrt(part.d[0] * part.d[0] + part.d[1] * part.d[1] + part.d[2] * part.d[2]);
    for (double& v : part.d) v /= n;
  }
  return static_cast<int>(summary.iterations.size());
}

int MechanismSolver::ProjectWork(int budget) {
  int iterations = 0;
  check_.holds = false;  // read only by this projection's own rounds
  // Near pairs may change as parts move: re-solve while the state breaks a hard term, with the
  // pairs the broad phase finds near it. The check covers every sample of every near pair, so a
  // pair that came near without colliding needs no further round.
  for (int round = 0; round < 3 && iterations < budget; ++round) {
    UpdateCollisionSet();
    const int round_budget = std::min(options_.max_iterations, budget - iterations);
    iterations += options_.method == ProjectionMethod::kFast ? ProjectWithCeres(round_budget) : ProjectWithBfgs();
    UpdateCollisionSet();
    last_projection_worst_ = MaxHardResidual(work_, nullptr);
    last_projection_parts_ = work_.parts;
    last_projection_fixed_ = problems_->fixed;
    if (last_projection_worst_ <= options_.hard_tolerance_mm) break;
  }
  return iterations;
}

int MechanismSolver::SolveFullWork() {
  UpdateCollisionSet();
  ceres::Solver::Options o;
  o.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  o.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  o.max_num_iterations = options_.max_full_iterations;
  if (std::isfinite(solve_deadline_)) o.max_solver_time_in_seconds = std::max(1e-3, solve_deadline_ - NowSeconds());
  o.function_tolerance = 1e-10;
  o.min_lm_diagonal = 1e-2;
  o.num_threads = 1;
  o.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(o, &problems_->full, &summary);
  if (std::getenv("COGFORM_DEBUG")) std::fprintf(stderr, "full: %s\n", summary.BriefReport().c_str());
  return static_cast<int>(summary.iterations.size());
}

bool MechanismSolver::IsValidNearSet() const {
  const double tol = options_.hard_tolerance_mm;
  check_.holds = false;
  const long long number = ++check_.number;
  double hard_worst = 0;
  if (!ForEachTerm(hard_, scope_ ? &scope_->hard_terms : nullptr, [&](const ConstraintTerm& t) {
        hard_worst = std::max(hard_worst, TermMaxAbs(t, work_));
        return hard_worst <= tol;
      }))
    return false;
  for (auto& [key, slot] : *pairs_) {
    if (!slot.near || (scope_ && !scope_->HasFree(slot.term))) continue;
    const double m = CollisionResidual(slot.term.components[0], slot.term.components[1], work_);
    if (m > tol) return false;
    std::swap(slot.checked_slacks, slack_scratch_);  // the slacks CollisionResidual left there
    slot.checked_worst = m;
    slot.checked = number;
  }
  check_.parts = work_.parts;
  check_.hard_worst = hard_worst;
  check_.holds = true;
  return true;
}

bool MechanismSolver::HasValidNearSetCheckAtWork() const {
  return check_.holds && SameStates(check_.parts, work_.parts);
}

double MechanismSolver::CollisionResidual(int a, int b, const Design& d) const {
  const double least = LeastCollisionSlack(a, b, d);
  return std::isfinite(least) ? std::max(0.0, -least) : 1e300;
}

double MechanismSolver::LeastCollisionSlack(int a, int b, const Design& d) const {
  // The slot's measure (its gap may be wider), or for a pair without one the same measure made
  // here: blocks in the term's order, a ground plane second.
  std::optional<CollisionPair> made;
  const CollisionPair* check;
  if (const CollisionSlot* slot = FindSlot(a, b)) {
    check = &static_cast<const SampleHingeCost<CollisionPair>&>(*slot->term.check).functor();
    a = slot->term.components[0], b = slot->term.components[1];
  } else {
    std::tie(a, b) = CollisionTermOrder(*template_, a, b);
    made = MakeCollisionPair(*template_, a, b, samples_);
    check = &*made;
  }
  const double* blocks[6] = {d.parts[a].x, d.parts[a].d, d.parts[a].s, d.parts[b].x, d.parts[b].d, d.parts[b].s};
  slack_scratch_.resize(check->num_residuals());
  check->Slacks(blocks, slack_scratch_.data());
  double least = 1e300;
  for (double slack : slack_scratch_) {
    if (!std::isfinite(slack)) return std::numeric_limits<double>::quiet_NaN();
    least = std::min(least, slack);
  }
  return least;
}

double MechanismSolver::CollisionSlack(int a, int b) const {
  const int n = static_cast<int>(template_->components.size());
  if (a < 0 || b < 0 || a >= n || b >= n || a == b || IsConnected(a, b)) return 1e300;
  return LeastCollisionSlack(a, b, work_);
}

double MechanismSolver::MaxHardResidual(const Design& d, std::vector<Violation>* violated) const {
  std::vector<Violation> bad;
  double worst = 0;
  // With a scope, d is work_ (a step's state): the terms that read no free part are as at valid_.
  const bool scoped = scope_ && &d == &work_;
  if (&d == &work_ && HasValidNearSetCheckAtWork() && check_.hard_worst <= options_.hard_tolerance_mm) {
    worst = check_.hard_worst;  // the same terms, measured at this state: none is violated
  } else {
    ForEachTerm(hard_, scoped ? &scope_->hard_terms : nullptr, [&](const ConstraintTerm& t) {
      double m = TermMaxAbs(t, d);
      worst = std::max(worst, m);
      if (m > options_.hard_tolerance_mm) bad.push_back({t.name, t.components, m, t.json_path});
      return true;
    });
  }
  if (scoped) worst = std::max(worst, scope_->held_worst);
  auto visit_pair = [&](int a, int b, double m) {
    worst = std::max(worst, m);
    if (m <= options_.hard_tolerance_mm) return;
    if (const CollisionSlot* slot = FindSlot(a, b)) {
      bad.push_back({slot->term.name, slot->term.components, m, ""});
    } else {
      ConstraintTerm term = MakeCollisionTerm(*template_, a, b, samples_);  // a violation: rare
      bad.push_back({term.name, term.components, m, ""});
    }
  };
  if (&d == &work_) {
    // Pairs outside the near set are farther apart (bounding spheres) than d_gap plus the
    // broad-phase margin, so they cannot collide; the set is current after every projection, and
    // when it was found at this very state its pass over the samples already gave each pair's worst.
    const bool is_near_set_state = SameStates(near_set_parts_, work_.parts);
    for (const auto& [key, slot] : *pairs_) {
      if (!slot.near || (scoped && !scope_->HasFree(slot.term))) continue;
      const int a = slot.term.components[0], b = slot.term.components[1];
      visit_pair(a, b, is_near_set_state ? slot.worst : CollisionResidual(a, b, d));
    }
  } else {
    ForEachPairWithinReach(d, 0, [&](int a, int b) { visit_pair(a, b, CollisionResidual(a, b, d)); });
  }
  for (const auto& f : problems_->fixed) {
    double off = std::abs(d.parts[f.component].s[f.slot] - f.value);
    worst = std::max(worst, off);
    if (off > options_.hard_tolerance_mm) bad.push_back({template_->components[f.component].id + ": fixed parameter", {f.component}, off, ""});
  }
  if (violated) SortViolations(std::move(bad), violated);
  return worst;
}

double MechanismSolver::ContainmentEnergy(const Design& d) const {
  if (SameStates(containment_energy_parts_, d.parts)) return containment_energy_;
  double e = 0;
  for (const auto& t : containment_) e += TermSquaredNorm(t, d);
  containment_energy_parts_ = d.parts;
  containment_energy_ = e / options_.containment_weight;
  return containment_energy_;
}

double MechanismSolver::ContainmentEnergyBelow(const Design& d, double limit) const {
  const double most = limit * options_.containment_weight;
  double e = 0;
  for (const auto& t : containment_) {
    if (t.functor == "exclusion_free_face") continue;  // the solve settles it (see the header)
    e += TermSquaredNorm(t, d);
    if (e > most) return std::numeric_limits<double>::infinity();
  }
  return e / options_.containment_weight;
}

double MechanismSolver::UserEnergy(const Design& d, int skip) const {
  double e = 0;
  for (const auto& u : d.user)
    if (u.component != skip) e += u.priority * (d.position(u.component) - u.target).squaredNorm();
  return e;
}

// The gradient of the energy at work_ (containment, and the user terms when asked), per block
// the containment step moves: axes move with the projection, the pinned part's place not at all.
MechanismSolver::EnergyGradient MechanismSolver::EnergyGradientAtWork(int pinned, bool with_user) {
  EnergyGradient gradient;
  const auto& comps = template_->components;
  if (with_user)
    for (const auto& u : work_.user) {
      if (u.component == pinned) continue;
      auto& g = gradient.blocks[{u.component, static_cast<int>(Block::kPosition)}];
      for (int k = 0; k < 3; ++k) g[k] += u.priority * (work_.parts[u.component].x[k] - u.target[k]) / options_.containment_weight;
    }
  ForEachTerm(containment_, scope_ ? &scope_->containment_terms : nullptr, [&](const ConstraintTerm& t) {
    int m = t.cost->num_residuals();
    std::vector<double> r(m);
    std::vector<const double*> params;
    std::vector<std::vector<double>> jac(t.blocks.size());
    std::vector<double*> jp;
    for (size_t b = 0; b < t.blocks.size(); ++b) {
      params.push_back(BlockPointer(work_, t.blocks[b]));
      jac[b].assign(m * t.cost->parameter_block_sizes()[b], 0);
      jp.push_back(jac[b].data());
    }
    t.cost->Evaluate(params.data(), r.data(), jp.data());
    for (size_t b = 0; b < t.blocks.size(); ++b) {
      if (t.blocks[b].block == Block::kAxis) continue;  // axes move with the projection
      if (t.blocks[b].block == Block::kPosition && t.blocks[b].component == pinned) continue;
      if (scope_ && scope_->role[t.blocks[b].component] != LocalScope::kFree) continue;  // held still
      int size = t.cost->parameter_block_sizes()[b];
      auto& g = gradient.blocks[{t.blocks[b].component, static_cast<int>(t.blocks[b].block)}];
      for (int k = 0; k < size; ++k) {
        if (t.blocks[b].block == Block::kScalars && !IsScalarFree(comps[t.blocks[b].component], k)) continue;
        for (int row = 0; row < m; ++row) g[k] += jac[b][row * size + k] * r[row];
      }
    }
    return true;
  });
  for (const auto& [key, g] : gradient.blocks)
    for (double v : g) gradient.biggest = std::max(gradient.biggest, std::abs(v));
  return gradient;
}

// The containment step of 5.2: move work_ along minus the gradient, scaled so that the largest
// coordinate change is step_mm, and keep the scalars within their bounds.
void MechanismSolver::StepDownEnergy(const EnergyGradient& gradient, double step_mm) {
  if (gradient.is_flat()) return;
  const double scale = step_mm / gradient.biggest;
  for (const auto& [key, g] : gradient.blocks) {
    double* p = BlockPointer(&work_, {key.first, static_cast<Block>(key.second)});
    for (int k = 0; k < kScalarCount; ++k) p[k] -= scale * g[k];
  }
  const auto& comps = template_->components;
  for (size_t i = 0; i < comps.size(); ++i)
    for (int k = 0; k < kScalarCount; ++k)
      if (IsScalarFree(comps[i], k) && (!scope_ || scope_->role[i] == LocalScope::kFree))
        work_.parts[i].s[k] = std::clamp(work_.parts[i].s[k], comps[i].bounds[k].lo, comps[i].bounds[k].hi);
}

bool IsAccepted(StepOutcome o) {
  return o == StepOutcome::kMoved || o == StepOutcome::kSolved || o == StepOutcome::kProjected ||
         o == StepOutcome::kSet || o == StepOutcome::kFixed;
}

bool IsRefusedBeforeSolving(StepOutcome o) {
  return o == StepOutcome::kNotDraggable || o == StepOutcome::kTargetNotFinite || o == StepOutcome::kParameterFixed ||
         o == StepOutcome::kOutOfBounds;
}

std::string OutcomeWords(StepOutcome o, bool pokes_out) {
  const std::string poking = pokes_out ? "; some parts still poke out of the shape" : "";
  switch (o) {
    case StepOutcome::kMoved: return "moved" + poking;
    case StepOutcome::kSolved: return "solved" + poking;
    case StepOutcome::kProjected: return "projected onto the constraints";
    case StepOutcome::kSet: return "set; the mechanism re-solved around it";
    case StepOutcome::kFixed: return "fixed; the mechanism re-solved around it";
    case StepOutcome::kRejected: return "rejected";
    case StepOutcome::kNotDraggable: return "this component cannot be dragged";
    case StepOutcome::kTargetNotFinite: return "the drag target is not a finite point";
    case StepOutcome::kParameterFixed: return "this parameter is fixed by the template";
    case StepOutcome::kOutOfBounds: return "outside its bounds";
  }
  return "";
}

void StepReport::Conclude(StepOutcome o, bool pokes_out, const std::string& detail) {
  outcome = o;
  // "rejected: the mechanism cannot follow this drag"; "outside its bounds [8, 60] (components[3])".
  const char* join = o == StepOutcome::kRejected ? ": " : " ";
  message = OutcomeWords(o, pokes_out) + (detail.empty() ? "" : join + detail);
}

StepReport MechanismSolver::Finish(StepReport r, double start) {
  // The working memory goes back to the kept state (a no-op when the step was accepted), so the
  // figures are measured on it with the near set that is current for it.
  work_.user = valid_.user;
  work_.parts = valid_.parts;
  UpdateCollisionSet();
  bool is_last_projected = SameStates(last_projection_parts_, work_.parts) && SameFixed(last_projection_fixed_, problems_->fixed);
  r.max_hard_residual = is_last_projected ? last_projection_worst_ : MaxHardResidual(work_, nullptr);
  r.containment_energy = StepContainmentEnergy(valid_);
  r.energy = UserEnergy(valid_, -1) + options_.containment_weight * r.containment_energy;
  r.parts_solved = scope_ ? static_cast<int>(scope_->free_parts.size()) : static_cast<int>(valid_.parts.size());
  r.milliseconds = (NowSeconds() - start) * 1e3;
  return r;
}

StepReport MechanismSolver::Project() {
  EndLocalScope();
  double start = NowSeconds();
  StepReport r;
  r.iterations = ProjectWork();
  double worst = MaxHardResidual(work_, &r.violated);
  if (worst <= options_.hard_tolerance_mm) {
    valid_.parts = work_.parts;
    r.Conclude(StepOutcome::kProjected);
  } else {
    r.Conclude(StepOutcome::kRejected, false, "the hard constraints cannot all be met from this state");
  }
  return Finish(r, start);
}

StepReport MechanismSolver::Drag(int component, const Eigen::Vector3d& target) {
  double start = NowSeconds();
  StepReport r;
  if (component < 0 || component >= static_cast<int>(work_.parts.size()) ||
      template_->components[component].kind == ComponentKind::kGroundPlane) {
    r.Conclude(StepOutcome::kNotDraggable);
    return Finish(r, start);
  }
  if (!target.allFinite()) {
    r.Conclude(StepOutcome::kTargetNotFinite);
    return Finish(r, start);
  }
  if (pinned_ != component) {
    EndLocalScope();
    Pin(pinned_, false);
    Pin(component, true);
  }
  if (BeginLocalScope(component)) {
    r = DragAttempts(component, target);
    if (r.accepted()) {
      scope_->kept = valid_.parts;
      return Finish(r, start);
    }
    // Nothing near the dragged part can follow: the whole mechanism may (a part held still may
    // have to move). Its iterations count in the step's.
    EndLocalScope();
    StepReport whole = DragAttempts(component, target);
    whole.iterations += r.iterations;
    whole.halvings += r.halvings;
    return Finish(whole, start);
  }
  return Finish(DragAttempts(component, target), start);
}

StepReport MechanismSolver::DragAttempts(int component, const Eigen::Vector3d& target) {
  StepReport r;
  double step = options_.initial_step_mm;
  Design best;
  double best_energy = 1e300;
  bool found = false;
  std::vector<Violation> violated;
  // Containment energy before the step: a step that makes it worse is the oscillation the
  // paper's halving of Delta is there to damp; one that does not is taken at once.
  double before = StepContainmentEnergy(valid_);
  // Every attempt starts at the same state, so at the same gradient: only Delta differs. In a
  // steady drag that state continues the last step's motion (DragContinuation), and its projection
  // gets DragContinuation::kBudget iterations; when it fails or runs out, the drag turned, and the
  // same Delta is tried from where the last step ended.
  const bool continues = options_.method == ProjectionMethod::kFast && options_.continue_drags;
  double share = continues ? last_drag_.ShareFor(component, target - valid_.position(component), valid_.parts) : 0;
  const double first_share = share;
  std::vector<ComponentState> start_parts;
  EnergyGradient gradient;
  auto start_at = [&](double continued) {
    work_.parts = valid_.parts;
    last_drag_.Continue(continued, template_->components, &work_.parts);
    if (scope_)  // the last step's motion is continued by the free parts alone: the rest hold still
      for (size_t p = 0; p < work_.parts.size(); ++p)
        if (scope_->role[p] != LocalScope::kFree) work_.parts[p] = valid_.parts[p];
    work_.SetPosition(component, target);
    start_parts = work_.parts;
    gradient = EnergyGradientAtWork(component, false);
  };
  start_at(share);
  while (true) {
    work_.parts = start_parts;
    StepDownEnergy(gradient, step);
    r.iterations += share > 0 ? ProjectWork(DragContinuation::kBudget) : ProjectWork();
    if (last_projection_worst_ <= options_.hard_tolerance_mm) {
      double e = StepContainmentEnergy(work_);
      if (e < best_energy) {
        best_energy = e;
        best = work_;
        found = true;
      }
      if (e <= 1e-12 || e <= before) break;
    } else {
      MaxHardResidual(work_, &violated);  // names them, for the report if no attempt succeeds
      if (share > 0) {
        share = 0;
        start_at(0);
        continue;
      }
    }
    // With no containment gradient every shorter step starts where this one did, and the
    // projection (deterministic) would land where it landed: a refused drag of a part well inside
    // the shape ran its three attempts alike.
    if (gradient.is_flat()) break;
    if (step / 2 < options_.min_step_mm) break;
    step /= 2;
    ++r.halvings;
  }
  // The scope's check reads only the terms of its free parts: it holds only while the others are
  // where valid_ has them (bit for bit), which is what a scope's step must leave.
  if (found && scope_)
    for (size_t p = 0; p < best.parts.size() && found; ++p)
      found = scope_->role[p] == LocalScope::kFree || std::memcmp(&best.parts[p], &valid_.parts[p], sizeof(ComponentState)) == 0;
  if (found) {
    if (continues) last_drag_.Remember(component, valid_.parts, best.parts);
    valid_.parts = best.parts;
    r.Conclude(StepOutcome::kMoved, best_energy > 1e-12);
  } else {
    r.violated = violated;
    r.Conclude(StepOutcome::kRejected, false, "the mechanism cannot follow this drag");
  }
  if (std::getenv("COGFORM_DEBUG"))
    std::fprintf(stderr, "drag %s: %d iterations, %d halvings, continued %.2f of the last step, %s%s\n",
                 template_->components[component].id.c_str(), r.iterations, r.halvings, first_share, found ? "moved" : "rejected",
                 scope_ ? (" (" + std::to_string(scope_->free_parts.size()) + " parts free)").c_str() : "");
  return r;
}

StepReport MechanismSolver::Release(int component) {
  double start = NowSeconds();
  Pin(pinned_, false);
  if (component >= 0 && component < static_cast<int>(valid_.parts.size())) {
    int u = valid_.UserConstraintOf(component);
    UserConstraint uc;
    uc.component = component;
    uc.target = valid_.position(component);
    if (u >= 0) uc.priority = valid_.user[u].priority, valid_.user[u] = uc;
    else valid_.user.push_back(uc);
  }
  StepReport r = SolveFully();
  r.milliseconds = (NowSeconds() - start) * 1e3;
  return r;
}

StepReport MechanismSolver::SolveFullyWhileGaining(StepReport last, int more, const std::function<bool()>& stop) {
  bool stopped = stop();
  for (int k = 0; k < more && !stopped && last.accepted() && last.containment_energy > 1e-12; ++k) {
    StepReport again = SolveFully();
    const bool gained = again.accepted() && again.containment_energy <= 0.9 * last.containment_energy;
    last = again;
    stopped = stop();
    if (!gained) break;
  }
  return last;
}

StepReport MechanismSolver::SolveFully() {
  double start = NowSeconds();
  Pin(pinned_, false);
  StepReport r;
  work_.parts = valid_.parts;
  work_.user = valid_.user;
  RebuildSoftTerms();
  auto energy = [&](const Design& d) { return UserEnergy(d, -1) + options_.containment_weight * ContainmentEnergy(d); };
  double best = energy(valid_);
  // 1. Eq. 7 with the hard constraints as heavy penalties, then projected back onto them: a
  //    long jump that is kept only if it lowers E.
  r.iterations += SolveFullWork();
  r.iterations += ProjectWork();
  if (MaxHardResidual(work_, nullptr) <= options_.hard_tolerance_mm && energy(work_) < best) {
    best = energy(work_);
    valid_.parts = work_.parts;
  }
  // 2. Differential manipulation without a pin: gradient steps on E, each projected onto the
  //    manifold, growing while they succeed and halving when they do not.
  double step = options_.initial_step_mm;
  // The gradient at valid_, made again only when a step moved it.
  std::optional<EnergyGradient> gradient;
  for (int k = 0; k < options_.max_descent_steps && best > 1e-12 && step >= options_.min_step_mm && NowSeconds() < solve_deadline_; ++k) {
    work_.parts = valid_.parts;
    if (!gradient) gradient = EnergyGradientAtWork(-1, true);
    if (gradient->is_flat()) break;  // E is flat here: no step can lower it
    StepDownEnergy(*gradient, step);
    r.iterations += ProjectWork();
    double e = energy(work_);
    if (MaxHardResidual(work_, nullptr) <= options_.hard_tolerance_mm && e < best - 1e-12) {
      best = e;
      valid_.parts = work_.parts;
      gradient.reset();
      step = std::min(step * 1.5, 4 * options_.initial_step_mm);
    } else {
      step /= 2;
      ++r.halvings;
    }
  }
  work_.parts = valid_.parts;
  // valid_ satisfied the hard constraints before and after.
  r.Conclude(StepOutcome::kSolved, ContainmentEnergy(valid_) > 1e-12);
  return Finish(r, start);
}

StepReport MechanismSolver::SetScalar(int component, int slot, double value, bool keep_fixed) {
  return SetScalars({{component, slot, value}}, keep_fixed);
}

StepReport MechanismSolver::SetScalars(const std::vector<FixedScalar>& values, bool keep_fixed) {
  double start = NowSeconds();
  StepReport r;
  for (const auto& v : values) {
    if (v.component < 0 || v.component >= static_cast<int>(work_.parts.size()) || v.slot < 0 || v.slot >= kScalarCount ||
        !IsScalarFree(template_->components[v.component], v.slot)) {
      r.Conclude(StepOutcome::kParameterFixed);
      return Finish(r, start);
    }
    const auto& c = template_->components[v.component];
    if (!std::isfinite(v.value) || v.value < c.bounds[v.slot].lo || v.value > c.bounds[v.slot].hi) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "[%g, %g] (%s)", c.bounds[v.slot].lo, c.bounds[v.slot].hi, c.json_path.c_str());
      r.Conclude(StepOutcome::kOutOfBounds, false, buf);
      return Finish(r, start);
    }
  }
  for (const auto& v : values) ReleaseScalar(v.component, v.slot);
  // Continuation: walk the values there together in steps of at most a quarter unit (tooth,
  // millimetre), projecting after each with the values held exactly (a subset manifold), so that
  // a large change follows the manifold instead of jumping. Scalars that a constraint ties (the
  // modules of meshing gears) are set together: one at a time, the first could not move alone.
  work_.parts = valid_.parts;
  std::vector<double> from;
  int steps = 1;
  for (const auto& v : values) {
    from.push_back(work_.parts[v.component].s[v.slot]);
    // At most 400 projections: a change of 100000 teeth (no bounds given) takes larger steps
    // rather than 400000 of them.
    steps = std::max(steps, static_cast<int>(std::clamp(std::ceil(4 * std::abs(v.value - from.back())), 1.0, 400.0)));
  }
  auto& fixed = problems_->fixed;
  const size_t first = fixed.size();
  for (const auto& v : values) fixed.push_back(v);
  for (const auto& v : values) HoldScalars(v.component, -1);
  for (int k = 1; k <= steps; ++k) {
    for (size_t i = 0; i < values.size(); ++i) {  // k == steps lands on the value exactly
      double at = k == steps ? values[i].value : from[i] + (values[i].value - from[i]) * k / steps;
      work_.parts[values[i].component].s[values[i].slot] = fixed[first + i].value = at;
    }
    r.iterations += ProjectWork();
    if (last_projection_worst_ > options_.hard_tolerance_mm) break;
  }
  double worst = MaxHardResidual(work_, &r.violated);
  bool met = worst <= options_.hard_tolerance_mm;
  for (const auto& v : values) met = met && work_.parts[v.component].s[v.slot] == v.value;
  if (met) {
    valid_.parts = work_.parts;
    r.Conclude(keep_fixed ? StepOutcome::kFixed : StepOutcome::kSet);
  } else {
    r.Conclude(StepOutcome::kRejected, false, "no valid mechanism with that value");
  }
  if (!r.accepted() || !keep_fixed) fixed.erase(fixed.begin() + first, fixed.end());
  for (const auto& v : values) HoldScalars(v.component, -1);
  return Finish(r, start);
}

// Which scalars of a component the solver may move: the template's free ones, less the fixed
// ones and the one being set (extra_slot, -1 for none). Held exactly through a subset manifold.
void MechanismSolver::HoldScalars(int component, int extra_slot) {
  EndLocalScope();  // the scope's problem has the manifolds it was made with
  const auto& c = template_->components[component];
  std::vector<int> constant;
  for (int k = 0; k < kScalarCount; ++k)
    if (!IsScalarFree(c, k) || k == extra_slot || IsFixed(component, k)) constant.push_back(k);
  double* s = work_.parts[component].s;
  ceres::Manifold* manifold = nullptr;
  if (!constant.empty() && constant.size() < kScalarCount) {
    problems_->manifolds.push_back(std::make_unique<ceres::SubsetManifold>(kScalarCount, constant));
    manifold = problems_->manifolds.back().get();
  }
  for (ceres::Problem* p : {&problems_->hard, &problems_->full}) {
    if (constant.size() == kScalarCount) {
      p->SetParameterBlockConstant(s);
    } else {
      p->SetParameterBlockVariable(s);
      p->SetManifold(s, manifold);
    }
  }
}

void MechanismSolver::Restore(const Design& d) {
  valid_.parts = d.parts;
  valid_.user = d.user;
  work_.parts = d.parts;
  work_.user = d.user;
  RebuildSoftTerms();
  UpdateCollisionSet();
}

bool MechanismSolver::ReleaseScalar(int component, int slot) {
  auto& fixed = problems_->fixed;
  for (auto it = fixed.begin(); it != fixed.end(); ++it) {
    if (it->component != component || it->slot != slot) continue;
    fixed.erase(it);
    HoldScalars(component, -1);
    return true;
  }
  return false;
}

void MechanismSolver::HoldScalar(int component, int slot) {
  if (IsFixed(component, slot)) return;
  problems_->fixed.push_back({component, slot, valid_.parts[component].s[slot]});
  work_.parts[component].s[slot] = valid_.parts[component].s[slot];
  HoldScalars(component, -1);
}

std::vector<FixedScalar> MechanismSolver::fixed_scalars() const { return problems_->fixed; }

bool MechanismSolver::IsFixed(int component, int slot) const {
  for (const auto& f : problems_->fixed)
    if (f.component == component && f.slot == slot) return true;
  return false;
}

Status MechanismSolver::RemoveUserConstraint(int component) {
  int u = valid_.UserConstraintOf(component);
  if (u < 0) return MakeError("component '" + template_->components[component].id + "' has no user constraint");
  valid_.user.erase(valid_.user.begin() + u);
  work_.user = valid_.user;
  RebuildSoftTerms();
  return Ok{};
}

void MechanismSolver::SetUserPriority(int component, double priority) {
  int u = valid_.UserConstraintOf(component);
  if (u >= 0) valid_.user[u].priority = priority;
  work_.user = valid_.user;
  RebuildSoftTerms();
}

void MechanismSolver::SetUserTarget(int component, const Eigen::Vector3d& target) {
  int u = valid_.UserConstraintOf(component);
  if (u >= 0) {
    valid_.user[u].target = target;
  } else {
    UserConstraint uc;
    uc.component = component;
    uc.target = target;
    valid_.user.push_back(uc);
  }
  work_.user = valid_.user;
  RebuildSoftTerms();
}

double MechanismSolver::MaxHardResidual(std::vector<Violation>* violated) const {
  double worst = 0;
  std::vector<Violation> bad;
  for (const auto& v : Evaluate()) {
    if (!v.term->is_hard) continue;
    worst = std::max(worst, v.max_abs_residual);
    if (v.max_abs_residual > options_.hard_tolerance_mm) bad.push_back({v.term->name, v.term->components, v.max_abs_residual, v.term->json_path});
  }
  if (violated) SortViolations(std::move(bad), violated);
  return worst;
}

std::vector<TermValue> MechanismSolver::Evaluate() const {
  std::vector<TermValue> out;
  for (const auto& t : hard_) out.push_back({&t, TermMaxAbs(t, valid_)});
  std::vector<std::pair<int, int>> near;
  ForEachPairWithinReach(valid_, options_.broad_phase_margin_mm, [&](int a, int b) { near.push_back({a, b}); });
  std::sort(near.begin(), near.end());
  for (auto [a, b] : near) {
    const ConstraintTerm& term = SlotOf(a, b)->term;
    out.push_back({&term, TermMaxAbs(term, valid_)});
  }
  for (auto* terms : {&containment_, &user_terms_})
    for (const auto& t : *terms) out.push_back({&t, TermMaxAbs(t, valid_)});
  return out;
}

}  // namespace cogform
