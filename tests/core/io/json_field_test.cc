// The typed JSON layer (io/json_field.h) and every JSON loader built on it: a value of the wrong
// type anywhere in a real file is an error with the file and a JSON path, never an exception.
#include "io/json_field.h"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <sstream>

#include "io/design_reader.h"
#include "io/edit_script.h"
#include "io/json_util.h"
#include "io/segmentation_json.h"
#include "io/session_file_reader.h"
#include "io/template_json.h"
#include "support/shapes.h"

namespace cogform {
namespace {

using nlohmann::json;

std::string Source(const std::string& relative) {
  std::ifstream in(std::string(COGFORM_SOURCE_DIR) + "/" + relative);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_FALSE(ss.str().empty()) << relative;
  return ss.str();
}

// `depth` arrays, one inside the next, as text: built without a json value, whose dump recurses.
std::string NestedArrays(size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

TEST(JsonField, PathsNameMembersAndElements) {
  const json doc = json::parse(R"({"components": [{"radius": "12"}]})");
  const JsonField root(doc, "t.json");
  EXPECT_EQ(root.path(), "$");
  const JsonField radius = root["components"][0]["radius"];
  EXPECT_EQ(radius.path(), "components[0].radius");
  auto r = radius.Number();
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "t.json: components[0].radius: expected a number, got \"12\"");
  auto missing = root["components"][0]["width"].Number();
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message, "t.json: components[0].width: missing number");
  EXPECT_FALSE(root["components"][3].has_value());
  EXPECT_EQ(root["components"][3]["id"].path(), "components[3].id");
}

TEST(JsonField, AMemberOfSomethingThatIsNoObjectReportsTheParentsType) {
  const json doc = json::parse(R"({"set": 5, "list": {"a": 1}})");
  const JsonField root(doc, "e.json");
  auto v = root["set"]["component"]["deeper"].String();
  ASSERT_FALSE(v.ok());
  EXPECT_EQ(v.error().message, "e.json: set: expected an object, got 5");
  auto e = root["list"][0].Number();
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error().message, "e.json: list: expected an array, got an object of 1 member");
  // A default applies to a missing member, not to one whose parent is the wrong type.
  EXPECT_FALSE(root["set"]["weight"].NumberOr(1.0).ok());
  EXPECT_EQ(*root["weight"].NumberOr(1.0), 1.0);
  EXPECT_EQ(root["set"].size(), 0u);
  EXPECT_TRUE(root["set"].Members().empty());
}

TEST(JsonField, WholeNumbersAreRangeCheckedNeverWrapped) {
  const json doc = json::parse(R"({"a": 12, "b": 4294967297, "c": 2.5, "d": 1e300, "e": -1, "f": 18446744073709551615,
                                  "g": 3.0, "h": "7", "i": true})");
  const JsonField root(doc, "s.json");
  EXPECT_EQ(*root["a"].Integer(1, 100), 12);
  EXPECT_EQ(*root["g"].Integer(1, 100), 3);
  for (const char* bad : {"b", "c", "d", "e", "f", "h", "i"}) {
    auto v = root[bad].Integer(1, 10000);
    ASSERT_FALSE(v.ok()) << bad;
    EXPECT_NE(v.error().message.find(std::string("s.json: ") + bad + ": expected a whole number from 1 to 10000"), std::string::npos)
        << v.error().message;
  }
  EXPECT_EQ(*root["b"].Integer(0, 1LL << 40), 4294967297LL);
}

TEST(JsonField, ValuesAreTypeChecked) {
  const json doc = json::parse(R"({"s": "x", "n": 1, "b": false, "v": [1, 2, "3"], "o": {}, "nul": null})");
  const JsonField root(doc, "f.json");
  EXPECT_EQ(*root["s"].String(), "x");
  EXPECT_FALSE(root["n"].String().ok());
  EXPECT_FALSE(root["s"].Bool().ok());
  EXPECT_EQ(*root["b"].Bool(), false);
  EXPECT_EQ(*root["nul"].BoolOr(true), true);
  auto v = root["v"].Vector3();
  ASSERT_FALSE(v.ok());
  EXPECT_EQ(v.error().message, "f.json: v[2]: expected a number, got \"3\"");
  EXPECT_TRUE(root["o"].Object("x").ok());
  auto not_array = root["o"].Array("expected an array of ids");
  ASSERT_FALSE(not_array.ok());
  EXPECT_EQ(not_array.error().message, "f.json: o: expected an array of ids, got {}");
  auto missing = root["absent"].Array("expected an array of ids");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message, "f.json: absent: expected an array of ids, and it is missing");
}

TEST(JsonField, BadValuesAreQuotedShortlyWithoutRecursion) {
  const std::string deep = NestedArrays(100000);
  const json doc = json::parse("{\"radius\": " + deep + ", \"name\": \"" + std::string(500, 'a') + "\"}");
  const JsonField root(doc, "t.json");
  auto r = root["radius"].Number();
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "t.json: radius: expected a number, got an array of 1 value");
  auto n = root["name"].Number();
  ASSERT_FALSE(n.ok());
  EXPECT_LT(n.error().message.size(), 120u);
  EXPECT_NE(n.error().message.find("aaa\"..."), std::string::npos) << n.error().message;
  EXPECT_EQ(QuoteJson(json("caf\xc3\xa9")), "\"caf\xc3\xa9\"");
}

// Every value of a real file, replaced in turn by values of other types (and by one nested
// 100,000 arrays deep): the loader returns a value or an error that names the file, and never
// throws. `load` returns the error message, or "" when the file loaded. With a stride k only every
// k-th value is replaced (a large file repeats its kinds of values part after part).
struct SweepCounts {
  int loads = 0, refusals = 0;
};

void CollectPointers(const json& j, std::vector<json::json_pointer>* out) {
  std::vector<std::pair<const json*, json::json_pointer>> stack{{&j, json::json_pointer()}};
  while (!stack.empty()) {
    auto [node, at] = stack.back();
    stack.pop_back();
    if (!at.empty()) out->push_back(at);
    if (node->is_object())
      for (auto it = node->begin(); it != node->end(); ++it) stack.push_back({&*it, at / it.key()});
    else if (node->is_array())
      for (size_t i = 0; i < node->size(); ++i) stack.push_back({&(*node)[i], at / i});
  }
}

SweepCounts SweepWrongTypes(const std::string& text, const std::string& source,
                            const std::function<std::string(const std::string&)>& load, size_t stride = 1) {
  const json doc = json::parse(text);
  std::vector<json::json_pointer> pointers;
  CollectPointers(doc, &pointers);
  const std::string kDeepMark = "\x01" "deep";
  const std::vector<json> replacements = {json(5), json(-1e300), json("x"), json::array(), json::object(), json(),
                                          json(true), json::array({1, 2}), json(kDeepMark)};
  SweepCounts counts;
  for (size_t p = 0; p < pointers.size(); p += stride)
    for (const json& replacement : replacements) {
      // The deep value costs a 200 kB parse: every seventh value gets it.
      if (replacement == json(kDeepMark) && (p / stride) % 7 != 0) continue;
      json mutated = doc;
      mutated[pointers[p]] = replacement;
      std::string mutated_text = mutated.dump();
      const std::string quoted_mark = json(kDeepMark).dump();
      if (auto at = mutated_text.find(quoted_mark); at != std::string::npos)
        mutated_text.replace(at, quoted_mark.size(), NestedArrays(100000));
      std::string error;
      try {
        error = load(mutated_text);
      } catch (const std::exception& e) {
        ADD_FAILURE() << source << " with " << pointers[p].to_string() << " = " << QuoteJson(replacement) << " threw: " << e.what();
        continue;
      }
      ++counts.loads;
      if (error.empty()) continue;
      ++counts.refusals;
      EXPECT_EQ(error.rfind(source + ":", 0), 0u) << pointers[p].to_string() << ": " << error;  // "f: path" or "f:line:col"
      EXPECT_EQ(error.find("json.exception"), std::string::npos) << pointers[p].to_string() << ": " << error;
    }
  return counts;
}

template <typename R>
std::string ErrorText(const Result<R>& r) {
  return r.ok() ? "" : r.error().message;
}

const MechanismTemplate& Template(const std::string& name) {
  static std::map<std::string, MechanismTemplate> loaded;
  auto it = loaded.find(name);
  if (it == loaded.end()) {
    auto t = LoadTemplate(std::string(COGFORM_SOURCE_DIR) + "/templates/" + name);
    EXPECT_TRUE(t.ok()) << t.error().message;
    it = loaded.emplace(name, *t).first;
  }
  return it->second;
}

TEST(JsonLoaders, EveryValueOfAWrongTypeInATemplateIsAnErrorWithItsPath) {
  for (const char* name : {"templates/drivetrain.json", "templates/windup.json", "tests/data/four_bar.json"}) {
    const size_t stride = std::string(name) == "templates/windup.json" ? 3 : 1;  // 1311 values, 44 parts alike
    SweepCounts c = SweepWrongTypes(
        Source(name), "t.json", [](const std::string& text) { return ErrorText(ParseTemplate(text, "t.json")); }, stride);
    EXPECT_GT(c.loads, 1000) << name;
    EXPECT_GT(c.refusals, c.loads / 2) << name;
  }
}

TEST(JsonLoaders, EveryValueOfAWrongTypeInAnEditScriptIsAnErrorWithItsPath) {
  SweepCounts c = SweepWrongTypes(Source("templates/edits/drivetrain_car.json"), "e.json", [](const std::string& text) {
    return ErrorText(ParseEditScript(text, "e.json", Template("drivetrain.json")));
  });
  EXPECT_GT(c.refusals, 50);
}

TEST(JsonLoaders, EveryValueOfAWrongTypeInADesignIsAnErrorWithItsPath) {
  SweepCounts c = SweepWrongTypes(Source("tests/fuzz/seeds/design/drivetrain_car.json"), "d.json", [](const std::string& text) {
    return ErrorText(ParseDesign(text, "d.json", Template("drivetrain.json")));
  });
  EXPECT_GT(c.refusals, 500);
}

TEST(JsonLoaders, EveryValueOfAWrongTypeInASessionIsAnErrorWithItsPath) {
  SweepCounts c = SweepWrongTypes(Source("tests/fuzz/seeds/session/drivetrain_car.json"), "s.json", [](const std::string& text) {
    auto contents = ParseSessionFile(text, "s.json");
    if (!contents) return contents.error().message;
    return ErrorText(ReadSessionState(*contents, "s.json", Template("drivetrain.json")));
  });
  EXPECT_GT(c.refusals, 500);
}

TEST(JsonLoaders, EveryValueOfAWrongTypeInASegmentationIsAnErrorWithItsPath) {
  TargetShape box;
  box.mesh = testing::MakeBox({-100, -60, 0}, {100, 60, 150});
  SweepCounts c = SweepWrongTypes(Source("templates/segmentations/windup_penguin.json"), "g.json", [&](const std::string& text) {
    return ErrorText(ParseSegmentation(text, "g.json", Template("windup.json"), box));
  });
  EXPECT_GT(c.refusals, 20);
}

// A document nested deeper than any cogform file is refused where it gets too deep, before any
// value of it is copied or quoted (copying one 100,000 levels deep overflowed the stack under
// AddressSanitizer: a session's design is copied whole).
TEST(JsonLoaders, ADocumentNestedTooDeeplyIsRefusedWhereItGetsTooDeep) {
  const std::string session = "{\"format\": \"cogform-session\", \"version\": 1,\n \"design\": {\"x\": " + NestedArrays(100000) + "}}";
  auto s = ParseSessionFile(session, "s.json");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message.rfind("s.json:2:", 0), 0u) << s.error().message;
  EXPECT_NE(s.error().message.find("nested more than 256 deep"), std::string::npos) << s.error().message;
  // 256 levels are allowed; brackets inside strings do not count.
  auto fine = ParseJsonText("{\"a\": " + NestedArrays(255) + ", \"b\": \"" + std::string(1000, '[') + "\\\"[\"}", "f.json");
  EXPECT_TRUE(fine.ok()) << fine.error().message;
  EXPECT_FALSE(ParseJsonText(NestedArrays(257), "f.json").ok());
}

// The cases the issue found crashing, by their messages.
TEST(JsonLoaders, TheWrongTypesThatOnceAbortedNameTheirPath) {
  std::string text = Source("templates/gear_train.json");
  json t = json::parse(text);
  t["name"] = 5;
  auto named = ParseTemplate(t.dump(), "t.json");
  ASSERT_FALSE(named.ok());
  EXPECT_EQ(named.error().message, "t.json: name: expected a string, got 5");

  auto set = ParseEditScript(R"({"edits": [{"set": 5}]})", "e.json", Template("drivetrain.json"));
  ASSERT_FALSE(set.ok());
  EXPECT_EQ(set.error().message.rfind("e.json: edits[0].set: expected {", 0), 0u) << set.error().message;
  EXPECT_NE(set.error().message.find("got 5"), std::string::npos) << set.error().message;

  json design = json::parse(Source("tests/fuzz/seeds/design/drivetrain_car.json"));
  for (const json& bad : {json::object(), json::parse(R"({"a": 1})"), json::array({5})}) {
    design["user_constraints"] = bad;
    auto d = ParseDesign(design.dump(), "d.json", Template("drivetrain.json"));
    ASSERT_FALSE(d.ok()) << bad.dump();
    EXPECT_EQ(d.error().message.rfind("d.json: user_constraints", 0), 0u) << d.error().message;
  }
}

}  // namespace
}  // namespace cogform
