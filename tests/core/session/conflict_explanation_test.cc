// Conflicts explained (issue 13 item 7): each of the four templates over-constrained, and the set
// the explanation names checked to be minimal by solving again without each of its members.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <set>

#include "io/template_json.h"
#include "session/conflict_explanation.h"
#include "util/text_format.h"

namespace cogform {
namespace {

std::string Source(const std::string& p) { return std::string(COGFORM_SOURCE_DIR) + "/" + p; }

struct Mechanism {
  MechanismTemplate t;
  Design valid;
  std::vector<FixedScalar> held;
};

// The template at its own start, projected onto its constraints (no shape: containment is soft
// and takes no part in what is refused).
Mechanism Open(const std::string& name) {
  Mechanism s;
  auto t = LoadTemplate(Source("templates/" + name));
  EXPECT_TRUE(t.ok()) << (t.ok() ? "" : t.error().message);
  if (!t.ok()) return s;
  s.t = *t;
  auto solver = MechanismSolver::Create(s.t, Design::FromTemplate(s.t), nullptr, SolverOptions{});
  EXPECT_TRUE(solver.ok());
  if (!solver.ok()) return s;
  EXPECT_TRUE((*solver)->Project().accepted());
  s.valid = (*solver)->design();
  return s;
}

std::vector<std::string> AllDeclarations(const MechanismTemplate& t) {
  std::vector<std::string> out;
  for (const auto& d : TemplateDeclarations(t)) out.push_back(d.json_path);
  return out;
}

// The request made again (one attempt, as the explanation makes it) with the given holds and only
// the given declarations of the template, on the parts they, the holds and the request name: the
// set alone, as conflict_explanation.h means it.
bool Met(const Mechanism& s, const ConflictRequest& request, const std::vector<FixedScalar>& held,
         const std::vector<std::string>& only) {
  SolverOptions o = ConflictTestOptions(SolverOptions{});
  std::set<int> parts;
  if (request.dragged >= 0) parts.insert(request.dragged);
  for (const auto& v : request.values) parts.insert(v.component);
  for (const auto& h : held) parts.insert(h.component);
  for (const auto& d : TemplateDeclarations(s.t)) {
    if (std::find(only.begin(), only.end(), d.json_path) == only.end()) o.without_declarations.push_back(d.json_path);
    else parts.insert(d.components.begin(), d.components.end());
  }
  o.only_components.assign(parts.begin(), parts.end());
  auto solver = MechanismSolver::Create(s.t, s.valid, nullptr, o);
  EXPECT_TRUE(solver.ok());
  if (!solver.ok()) return false;
  for (const auto& h : held) (*solver)->HoldScalar(h.component, h.slot);
  StepReport r = request.dragged >= 0 ? (*solver)->Drag(request.dragged, request.target) : (*solver)->SetScalars(request.values);
  return r.accepted();
}

// The refused request explained; then every member but the request taken out alone makes it pass.
void ExpectMinimalConflict(const Mechanism& s, const ConflictRequest& request, const std::string& label) {
  ASSERT_FALSE(Met(s, request, s.held, AllDeclarations(s.t))) << label << ": the over-constrained request must be refused";
  SolverOptions o;
  auto solver = MechanismSolver::Create(s.t, s.valid, nullptr, o);
  ASSERT_TRUE(solver.ok());
  for (const auto& h : s.held) (*solver)->HoldScalar(h.component, h.slot);
  StepReport refused = request.dragged >= 0 ? (*solver)->Drag(request.dragged, request.target) : (*solver)->SetScalars(request.values);
  ASSERT_FALSE(refused.accepted());
  ConflictInput in;
  in.mechanism = &s.t, in.valid = &s.valid, in.held = s.held, in.options = o, in.violated = refused.violated;
  in.budget_ms = 1e9;  // the test checks the set, not the time
  ConflictExplanation why = ExplainConflict(in, request);
  std::printf("[ conflict ] %s: %s (%d solves, %.1f ms)\n", label.c_str(), why.Sentence().c_str(), why.solves, why.milliseconds);
  ASSERT_GE(why.members.size(), 2u) << label << ": " << why.Sentence();
  EXPECT_TRUE(why.minimal) << label;
  EXPECT_NE(why.Sentence().find("remove one"), std::string::npos) << why.Sentence();
  // The members as holds and declarations.
  std::vector<FixedScalar> held;
  std::vector<std::string> declarations;
  for (size_t k = 1; k < why.members.size(); ++k) {
    const ConflictMember& m = why.members[k];
    EXPECT_FALSE(m.components.empty()) << m.what;
    if (!m.json_path.empty()) {
      declarations.push_back(m.json_path);
      continue;
    }
    bool found = false;
    for (const auto& h : s.held)
      if (m.what.find(s.t.components[h.component].id + "'s") == 0) held.push_back(h), found = true;
    EXPECT_TRUE(found) << m.what;
  }
  // The members alone: refused. Without any one of them: met.
  EXPECT_FALSE(Met(s, request, held, declarations)) << label;
  for (size_t k = 0; k < declarations.size(); ++k) {
    std::vector<std::string> fewer = declarations;
    fewer.erase(fewer.begin() + k);
    EXPECT_TRUE(Met(s, request, held, fewer)) << label << ": without " << declarations[k] << " the rest should hold";
  }
  for (size_t k = 0; k < held.size(); ++k) {
    std::vector<FixedScalar> fewer = held;
    fewer.erase(fewer.begin() + k);
    EXPECT_TRUE(Met(s, request, fewer, declarations)) << label << ": without holding " << s.t.components[held[k].component].id
                                                      << " the rest should hold";
  }
}

// A drag far beyond what the part is fixed to: the chain that ties it down conflicts with it.
TEST(ConflictExplanation, AFarDragNamesAMinimalSetInEachTemplate) {
  const struct {
    const char* file;
    const char* component;
  } cases[] = {{"drivetrain.json", "gear_b"}, {"rotors.json", "gear_1a"}, {"windup.json", "knee_l"}, {"tapping.json", "ellipse_2"}};
  for (const auto& c : cases) {
    Mechanism s = Open(c.file);
    int i = s.t.IndexOf(c.component);
    ASSERT_GE(i, 0) << c.component;
    ConflictRequest request;
    request.dragged = i;
    request.target = s.valid.position(i) + Eigen::Vector3d(0, 0, 400);
    ExpectMinimalConflict(s, request, std::string(c.file) + " " + c.component);
  }
}

// A group of many parts is named by three of them and a count, each part once.
TEST(ConflictExplanation, AGroupOfManyPartsIsDescribedShortly) {
  Mechanism s = Open("windup.json");
  std::vector<int> components;
  std::string words = DescribeDeclaration(s.t, "functional[0]", &components);
  std::set<int> once(components.begin(), components.end());
  EXPECT_EQ(once.size(), components.size()) << words;
  EXPECT_GT(components.size(), 10u);
  EXPECT_NE(words.find(Printf(" and %zu more parts (functional[0])", components.size() - 3)), std::string::npos) << words;
  EXPECT_LT(words.size(), 120u) << words;
  // A declaration of two parts names both.
  EXPECT_EQ(DescribeDeclaration(s.t, "connections[3]", nullptr), "thigh_front_l fixed on knee_l (connections[3])");
}

// DRIVETRAIN's wheels must roll 5.56 mm per motor radian: with the wheels' radii and the other
// gears' teeth held, a new pinion cannot keep it. The set names the held teeth, the held radius
// and the speed spec, and nothing it does not need.
TEST(ConflictExplanation, HeldTeethAndTheWheelSpeedConflictWithANewPinion) {
  Mechanism s = Open("drivetrain.json");
  for (const char* id : {"gear_a", "gear_b", "gear_rear"}) s.held.push_back({s.t.IndexOf(id), slot::kTeeth, 0});
  for (const char* id : {"wheel_rl", "wheel_rr", "wheel_fl", "wheel_fr"}) s.held.push_back({s.t.IndexOf(id), slot::kRadius, 0});
  for (auto& h : s.held) h.value = s.valid.parts[h.component].s[h.slot];
  int pinion = s.t.IndexOf("pinion");
  ConflictRequest request;
  request.values = {{pinion, slot::kTeeth, s.valid.parts[pinion].s[slot::kTeeth] + 3}};
  ExpectMinimalConflict(s, request, "drivetrain pinion teeth");
}

}  // namespace
}  // namespace cogform
