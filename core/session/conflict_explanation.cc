#include "session/conflict_explanation.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <unordered_map>

#include "constraints/expand_template.h"
#include "model/component_kind.h"
#include "model/connection_catalogue.h"
#include "util/text_format.h"

namespace cogform {
namespace {

double Now() { return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

std::string Number(double v) { return Printf("%g", v); }

std::string ScalarName(const MechanismTemplate& t, int component, int slot) {
  const auto& scalars = KindInfo(t.components[component].kind).scalars;
  return t.components[component].id + "'s " + (slot >= 0 && slot < static_cast<int>(scalars.size()) ? scalars[slot] : "parameter");
}

// A candidate that may be taken out: a held parameter or a declaration.
struct Candidate {
  bool is_held = false;
  FixedScalar held{};
  std::string json_path;
  int declaration = -1;  // its index among the template's declarations
};

}  // namespace

std::vector<Declaration> TemplateDeclarations(const MechanismTemplate& t) {
  std::vector<Declaration> out;
  std::unordered_map<std::string, size_t> index;  // a 20,000-part template has 40,000 declarations
  auto declare = [&](const std::string& path, std::vector<int> components, std::vector<int> placed = {}) {
    if (path.empty() || !index.emplace(path, out.size()).second) return;
    out.push_back({path, std::move(components), std::move(placed)});
  };
  for (const auto& c : t.connections) declare(c.json_path, {c.a, c.b}, {c.a, c.b});
  for (const auto& f : t.functionals) declare(f.json_path, f.parts);
  for (size_t i = 0; i < t.components.size(); ++i) declare(t.components[i].json_path, {static_cast<int>(i)});
  // ... and every part its terms take: a wheel speed spec names the wheels, its terms the gears too.
  if (auto terms = ExpandHardConstraints(t))
    for (const auto& term : *terms) {
      auto it = index.find(term.json_path);
      if (it == index.end()) continue;
      auto& parts = out[it->second].components;
      for (int i : term.components)
        if (std::find(parts.begin(), parts.end(), i) == parts.end()) parts.push_back(i);
      auto& placed = out[it->second].placed;
      for (const BlockRef& b : term.blocks)
        if (b.block != Block::kScalars && std::find(placed.begin(), placed.end(), b.component) == placed.end())
          placed.push_back(b.component);
    }
  return out;
}

SolverOptions ConflictTestOptions(const SolverOptions& base) {
  SolverOptions o = base;
  o.min_step_mm = o.initial_step_mm;  // the step is tried once, not again at half its length
  // ... and a projection that plateaus far from the manifold is taken as refused at once.
  o.stall_iterations = 20;
  return o;
}

std::string DescribeDeclaration(const MechanismTemplate& t, const std::string& json_path, std::vector<int>* components) {
  auto id = [&](int i) { return i >= 0 && i < static_cast<int>(t.components.size()) ? t.components[i].id : "?"; };
  for (const auto& c : t.connections) {
    if (c.json_path != json_path) continue;
    if (components) components->insert(components->end(), {c.a, c.b});
    const ConnectionRule* rule = RuleOf(t, c);
    return id(c.a) + " " + (rule ? rule->verb : ConnectionTypeName(c.type)) + " " + id(c.b) + " (" + json_path + ")";
  }
  for (const auto& f : t.functionals) {
    if (f.json_path != json_path) continue;
    // Each part once; a group of many (a proportional scale) by its first three and a count.
    std::vector<int> listed;
    for (int i : f.parts)
      if (std::find(listed.begin(), listed.end(), i) == listed.end()) listed.push_back(i);
    if (components) components->insert(components->end(), listed.begin(), listed.end());
    std::string parts;
    const size_t shown = listed.size() > 4 ? 3 : listed.size();
    for (size_t k = 0; k < shown; ++k) parts += (k == 0 ? "" : k + 1 == listed.size() ? " and " : ", ") + id(listed[k]);
    if (shown < listed.size()) parts += Printf(" and %zu more parts", listed.size() - shown);
    std::string what = FunctionalTypeName(f.type);
    std::replace(what.begin(), what.end(), '_', ' ');
    return what + " of " + parts + " (" + json_path + ")";
  }
  for (size_t i = 0; i < t.components.size(); ++i)
    if (t.components[i].json_path == json_path) {
      if (components) components->push_back(static_cast<int>(i));
      return t.components[i].id + "'s bounds and sizes (" + json_path + ")";
    }
  return json_path;
}

std::string ConflictExplanation::Sentence() const {
  if (members.empty()) return "";
  if (members.size() == 1)
    return members[0].what + " cannot be met even with every parameter released and every declaration it meets taken out";
  std::string list;
  for (size_t k = 0; k < members.size(); ++k)
    list += (k == 0 ? "" : k + 1 == members.size() ? " and " : ", ") + members[k].what;
  return list + (members.size() == 2 ? " cannot both hold" : " cannot all hold") + ": remove one" +
         (minimal ? "" : " (the search ran out of time: the set may hold more than it needs)");
}

ConflictExplanation ExplainConflict(const ConflictInput& in, const ConflictRequest& request) {
  const double start = Now();
  const MechanismTemplate& t = *in.mechanism;
  ConflictExplanation out;
  std::vector<std::string> declarations;
  std::vector<std::vector<int>> named, placed;
  std::unordered_map<std::string, int> index_of;
  for (auto& d : TemplateDeclarations(t)) {
    index_of.emplace(d.json_path, static_cast<int>(declarations.size()));
    declarations.push_back(d.json_path), named.push_back(std::move(d.components)), placed.push_back(std::move(d.placed));
  }
  std::vector<char> is_candidate(declarations.size(), 0);

  // The candidates: the user's holds (but the ones the set itself asks for), then declarations.
  std::vector<Candidate> candidates;
  for (const auto& h : in.held) {
    bool asked = std::any_of(request.values.begin(), request.values.end(),
                             [&](const FixedScalar& v) { return v.component == h.component && v.slot == h.slot; });
    if (!asked) candidates.push_back({true, h, "", -1});
  }
  auto add_declaration = [&](int d) {
    if (is_candidate[d]) return false;
    is_candidate[d] = 1;
    candidates.push_back({false, {}, declarations[d], d});
    return true;
  };
  for (const auto& v : in.violated)
    if (auto it = index_of.find(v.declaration); it != index_of.end()) add_declaration(it->second);

  // The refused step made by a solver that knows only the candidates marked on (every other
  // declaration left out); one attempt, no halving of the step.
  const SolverOptions options = ConflictTestOptions(in.options);
  const int n = static_cast<int>(t.components.size());
  std::vector<int> asked_parts;
  if (request.dragged >= 0) asked_parts.push_back(request.dragged);
  for (const auto& v : request.values) asked_parts.push_back(v.component);
  auto met = [&](const std::vector<char>& on) {
    SolverOptions o = options;
    // Only the parts the set names take part: the others are not asked anything by it, and a
    // test of a few declarations solves a few parts of the many.
    // A part the set reads only by its sizes (a scale group's member no joint of it names) takes
    // part by them alone: no collisions, its place held.
    std::vector<char> named_part(n, 0), placed_part(n, 0), kept(declarations.size(), 0);
    for (int i : asked_parts) named_part[i] = placed_part[i] = 1;
    for (size_t k = 0; k < candidates.size(); ++k) {
      if (!on[k]) continue;
      if (candidates[k].is_held) named_part[candidates[k].held.component] = 1;
      else kept[candidates[k].declaration] = 1;
    }
    for (size_t d = 0; d < declarations.size(); ++d) {
      if (!kept[d]) {
        o.without_declarations.push_back(declarations[d]);
        continue;
      }
      for (int i : named[d]) named_part[i] = 1;
      for (int i : placed[d]) placed_part[i] = 1;
    }
    for (int i = 0; i < n; ++i) {
      if (named_part[i]) o.only_components.push_back(i);
      if (named_part[i] && !placed_part[i]) o.sizes_only.push_back(i);
    }
    auto solver = MechanismSolver::Create(t, *in.valid, in.grid, o, in.segmentation);
    ++out.solves;
    if (!solver) return true;  // cannot be built without them: counted as met, so they stay
    for (size_t k = 0; k < candidates.size(); ++k)
      if (on[k] && candidates[k].is_held) (*solver)->HoldScalar(candidates[k].held.component, candidates[k].held.slot);
    StepReport r = request.dragged >= 0 ? (*solver)->Drag(request.dragged, request.target)
                                        : (*solver)->SetScalars(request.values, request.keep_fixed);
    return r.accepted();
  };
  auto over_budget = [&] { return Now() - start > in.budget_ms; };

  // 1. The candidates nearest the request first (by how many declarations away from the parts it
  //    asks of their parts are): a conflict is a few declarations round the request. Prefixes of
  //    that order are tried with lengths 1, 2, 4, ... until one refuses the step, then the
  //    shortest refusing prefix is searched for between the last two: a few tests, each of a
  //    few parts.
  {
    std::vector<std::vector<int>> declarations_of(n);
    for (size_t d = 0; d < named.size(); ++d)
      for (int i : named[d]) declarations_of[i].push_back(static_cast<int>(d));
    std::vector<int> depth(n, n + 1);
    std::vector<int> frontier;
    for (int i : asked_parts) depth[i] = 0, frontier.push_back(i);
    for (int level = 1; !frontier.empty(); ++level) {
      std::vector<int> next;
      for (int i : frontier)
        for (int d : declarations_of[i])
          for (int j : named[d])
            if (depth[j] > level) depth[j] = level, next.push_back(j);
      frontier = std::move(next);
    }
    std::vector<std::pair<int, size_t>> order;  // (distance, index)
    for (size_t k = 0; k < candidates.size(); ++k) {
      const Candidate& c = candidates[k];
      int d = n + 1;
      if (c.is_held) d = depth[c.held.component];
      else
        for (int i : named[c.declaration]) d = std::min(d, depth[i]);
      order.push_back({d, k});
    }
    std::stable_sort(order.begin(), order.end(),
                     [](const auto& x, const auto& y) { return x.first < y.first; });
    std::vector<Candidate> sorted;
    for (const auto& [d, k] : order) sorted.push_back(candidates[k]);
    candidates = std::move(sorted);
  }
  auto prefix = [&](size_t length) {
    std::vector<char> on(candidates.size(), 0);
    std::fill(on.begin(), on.begin() + static_cast<long>(std::min(length, on.size())), 1);
    return on;
  };
  size_t met_length = 0, refused_length = 0;
  for (size_t step = 1; refused_length == 0 && met_length < candidates.size() && !over_budget(); step *= 2) {
    const size_t length = std::min(candidates.size(), met_length + step);
    if (met(prefix(length))) met_length = length;
    else refused_length = length;
  }
  while (refused_length > met_length + 1 && !over_budget()) {
    const size_t mid = (met_length + refused_length) / 2;
    if (met(prefix(mid))) met_length = mid;
    else refused_length = mid;
  }
  if (refused_length == 0 && met_length < candidates.size()) return out;  // out of time before any refused
  std::vector<char> on = prefix(refused_length);
  // Every candidate together still lets the step pass: grow the set along the template's
  // connections until it alone refuses it, with the declarations naming a component that one
  // already in the set names.
  if (refused_length == 0) {
    on.assign(candidates.size(), 1);
    while (met(on)) {
      std::vector<char> reached(n, 0);
      for (int i : asked_parts) reached[i] = 1;
      for (const auto& c : candidates) {
        if (c.is_held) reached[c.held.component] = 1;
        else
          for (int i : named[c.declaration]) reached[i] = 1;
      }
      bool added = false;
      for (size_t d = 0; d < declarations.size(); ++d) {
        if (is_candidate[d]) continue;
        if (std::any_of(named[d].begin(), named[d].end(), [&](int i) { return reached[i] != 0; }))
          added = add_declaration(static_cast<int>(d)) || added;
      }
      on.assign(candidates.size(), 1);
      if (!added || over_budget()) return out;  // nothing refuses it alone (or no time): no set to name
    }
  }
  // 2. Deletion filtering. A large set (one grown along the connections) is first taken out in
  //    blocks, halving the block each pass, from the farthest candidates towards the request: a
  //    block the rest still refuse without stays out. Then each candidate out in turn, kept out
  //    while the rest still refuse. The solver's answers are those of a local solve, not always
  //    monotone (a member that was needed beside others may not be once they are out): the
  //    single passes repeat until every member that stays was found needed against the final set.
  auto on_indices = [&]() {
    std::vector<size_t> idx;
    for (size_t k = 0; k < candidates.size(); ++k)
      if (on[k]) idx.push_back(k);
    return idx;
  };
  for (size_t block = on_indices().size() / 2; block >= 2 && !over_budget(); block /= 2) {
    const std::vector<size_t> idx = on_indices();
    for (size_t end = idx.size(); end > 0 && !over_budget(); end -= std::min(end, block)) {
      const size_t first = end - std::min(end, block);
      for (size_t j = first; j < end; ++j) on[idx[j]] = 0;
      if (met(on))
        for (size_t j = first; j < end; ++j) on[idx[j]] = 1;  // a member is among them
    }
  }
  out.minimal = false;
  for (bool changed = true; changed && !over_budget();) {
    changed = false;
    bool tested_all = true;
    for (size_t k = 0; k < candidates.size(); ++k) {
      if (!on[k]) continue;
      if (over_budget()) {
        tested_all = false;
        break;
      }
      on[k] = 0;
      if (met(on)) on[k] = 1;  // needed: it stays
      else changed = true;
    }
    out.minimal = tested_all && !changed;
  }

  ConflictMember asked;
  if (request.dragged >= 0) {
    char at[96];
    std::snprintf(at, sizeof at, " dragged to (%.1f, %.1f, %.1f)", request.target.x(), request.target.y(), request.target.z());
    asked.what = t.components[request.dragged].id + at;
    asked.components = {request.dragged};
  } else {
    for (size_t k = 0; k < request.values.size(); ++k) {
      const FixedScalar& v = request.values[k];
      asked.what += (k ? " and " : "") + ScalarName(t, v.component, v.slot) + " set to " + Number(v.value);
      asked.components.push_back(v.component);
    }
  }
  out.members.push_back(asked);
  for (size_t k = 0; k < candidates.size(); ++k) {
    if (!on[k]) continue;
    ConflictMember m;
    if (candidates[k].is_held) {
      const FixedScalar& h = candidates[k].held;
      m.what = ScalarName(t, h.component, h.slot) + " held at " + Number(in.valid->parts[h.component].s[h.slot]);
      m.components = {h.component};
    } else {
      m.json_path = candidates[k].json_path;
      m.what = DescribeDeclaration(t, m.json_path, &m.components);
    }
    out.members.push_back(m);
  }
  out.milliseconds = Now() - start;
  return out;
}

}  // namespace cogform
