// The catalogues of kinds and connections: what the loader accepts is what the solver expands and
// what FORMAT.md says, entry by entry.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "constraints/expand_template.h"
#include "model/catalogue_tables.h"
#include "model/connection_catalogue.h"

namespace cogform {
namespace {

using K = ComponentKind;

const ConnectionType kTypes[] = {ConnectionType::kFix, ConnectionType::kSlide, ConnectionType::kTouch,
                                 ConnectionType::kParallel};

// Two components of the given kinds with positive sizes, joined by one connection.
MechanismTemplate Pair(ConnectionType type, ComponentKind a, ComponentKind b, const std::string& at) {
  MechanismTemplate t;
  t.name = "pair";
  for (ComponentKind k : {a, b}) {
    ComponentSpec c;
    c.kind = k;
    c.id = std::string(KindInfo(k).name) + "_" + std::to_string(t.components.size());
    c.json_path = "components[" + std::to_string(t.components.size()) + "]";
    c.scalars = {10, 4, 20, 1};
    t.components.push_back(c);
  }
  Connection c;
  c.type = type, c.a = 0, c.b = 1, c.at = at, c.json_path = "connections[0]";
  t.connections.push_back(c);
  return t;
}

TEST(ConnectionCatalogue, EveryKindHasItsOwnEntry) {
  for (int k = 0; k < static_cast<int>(AllKinds().size()); ++k) {
    EXPECT_EQ(static_cast<int>(AllKinds()[k].kind), k) << AllKinds()[k].name;
    EXPECT_EQ(KindFromName(AllKinds()[k].name), AllKinds()[k].kind);
  }
}

// Each entry, with each kind it takes as a and b and each `at`, is accepted by the loader's check
// and expands into terms that name the connection.
TEST(ConnectionCatalogue, EveryEntryIsAcceptedAndExpandsIntoItsTerms) {
  int checked = 0;
  for (const ConnectionRule& rule : ConnectionRules())
    for (ComponentKind a : rule.a)
      for (ComponentKind b : rule.b)
        for (const std::string& at : rule.at) {
          const std::string what = std::string(ConnectionTypeName(rule.type)) + " " + KindInfo(a).name + " / " +
                                   KindInfo(b).name + " at '" + at + "'";
          EXPECT_EQ(ConnectionProblem(rule.type, a, b, at), "") << what;
          EXPECT_EQ(FindConnectionRule(rule.type, a, b), &rule) << what << ": two entries claim it";
          MechanismTemplate t = Pair(rule.type, a, b, at);
          auto terms = ExpandHardConstraints(t);
          ASSERT_TRUE(terms.ok()) << what << ": " << terms.error().message;
          int named = 0;
          for (const auto& term : *terms) named += term.json_path == "connections[0]";
          EXPECT_GE(named, 1) << what << " expands into no term";
          // Joined parts are not checked for collision; an orientation constraint leaves them checked.
          EXPECT_EQ(ConnectedPairs(t).size(), rule.joins ? 1u : 0u) << what;
          ++checked;
        }
  EXPECT_GE(checked, 30);
}

// Every other pair of kinds is refused with what the type joins, or with the order to use.
TEST(ConnectionCatalogue, EveryOtherPairIsRefusedWithWhatItsTypeJoins) {
  for (ConnectionType type : kTypes)
    for (const auto& a : AllKinds())
      for (const auto& b : AllKinds()) {
        if (FindConnectionRule(type, a.kind, b.kind)) continue;
        std::string why = ConnectionProblem(type, a.kind, b.kind, "");
        const std::string what = std::string(ConnectionTypeName(type)) + " " + a.name + " / " + b.name;
        ASSERT_NE(why, "") << what;
        EXPECT_NE(why.find(std::string("'") + a.name + "' and '" + b.name + "' is not possible"), std::string::npos) << why;
        if (FindConnectionRule(type, b.kind, a.kind))
          EXPECT_NE(why.find("in this order: make '" + std::string(b.name) + "' a"), std::string::npos) << why;
        else
          EXPECT_NE(why.find(std::string(ConnectionTypeName(type)) + " joins "), std::string::npos) << why;
        // The loader's refusal reaches the solver too: a template built in code gets the same reason.
        MechanismTemplate t = Pair(type, a.kind, b.kind, "");
        auto terms = ExpandHardConstraints(t);
        ASSERT_FALSE(terms.ok()) << what;
        EXPECT_NE(terms.error().message.find("connections[0]: " + why), std::string::npos) << terms.error().message;
      }
}

TEST(ConnectionCatalogue, AnAtAnEntryDoesNotTakeIsRefusedWithTheValuesItTakes) {
  std::string why = ConnectionProblem(ConnectionType::kTouch, K::kSpurGear, K::kSpurGear, "end+");
  EXPECT_EQ(why, "TOUCH of a 'spur_gear' to a 'spur_gear' takes no 'at', not \"end+\"");
  why = ConnectionProblem(ConnectionType::kFix, K::kWheel, K::kAxle, "crank");
  EXPECT_EQ(why, "FIX of a 'wheel' to a 'axle' takes at = \"end+\" or \"end-\", or none, not \"crank\"");
  why = ConnectionProblem(ConnectionType::kFix, K::kSteering, K::kAxle, "");
  EXPECT_EQ(why, "FIX of a 'steering' to a 'axle' takes at = \"center\", \"end+\" or \"end-\"");
}

TEST(ConnectionCatalogue, PlainReasons) {
  EXPECT_EQ(ConnectionProblem(ConnectionType::kTouch, K::kSpurGear, K::kSpurGear, ""), "");
  EXPECT_EQ(ConnectionProblem(ConnectionType::kFix, K::kWheel, K::kAxle, "end+"), "");
  EXPECT_NE(ConnectionProblem(ConnectionType::kFix, K::kAxle, K::kWheel, ""), "");
  EXPECT_NE(ConnectionProblem(ConnectionType::kSlide, K::kMotor, K::kAxle, ""), "");
  EXPECT_NE(ConnectionProblem(ConnectionType::kFix, K::kSteering, K::kAxle, ""), "");
  // Bevel gears mesh with bevel gears only, and mount on axles like spur gears.
  EXPECT_EQ(ConnectionProblem(ConnectionType::kTouch, K::kBevelGear, K::kBevelGear, ""), "");
  EXPECT_EQ(ConnectionProblem(ConnectionType::kFix, K::kBevelGear, K::kAxle, ""), "");
  std::string mixed = ConnectionProblem(ConnectionType::kTouch, K::kBevelGear, K::kSpurGear, "");
  EXPECT_NE(mixed.find("'bevel_gear' and 'spur_gear' is not possible"), std::string::npos) << mixed;
  EXPECT_EQ(ConnectionProblem(ConnectionType::kParallel, K::kPin, K::kPin, ""), "");
  std::string bar = ConnectionProblem(ConnectionType::kParallel, K::kPin, K::kBar, "");
  EXPECT_NE(bar.find("a PARALLEL connection between 'pin' and 'bar' is not possible"), std::string::npos) << bar;
  EXPECT_NE(ConnectionProblem(ConnectionType::kParallel, K::kPin, K::kPin, "end+"), "");
}

// FORMAT.md's two tables are the catalogue's (cogform catalogue prints them).
TEST(ConnectionCatalogue, FormatMdHoldsTheTablesMadeFromTheCatalogue) {
  std::ifstream in(std::string(COGFORM_SOURCE_DIR) + "/templates/FORMAT.md");
  ASSERT_TRUE(in.good());
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find(ComponentTableMarkdown()), std::string::npos)
      << "templates/FORMAT.md's component table differs from the catalogue; `cogform catalogue` prints it:\n"
      << ComponentTableMarkdown();
  EXPECT_NE(text.str().find(ConnectionTableMarkdown()), std::string::npos)
      << "templates/FORMAT.md's connection table differs from the catalogue; `cogform catalogue` prints it:\n"
      << ConnectionTableMarkdown();
}

}  // namespace
}  // namespace cogform
