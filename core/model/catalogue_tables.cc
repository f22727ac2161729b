#include "model/catalogue_tables.h"

#include "model/component_kind.h"
#include "model/connection_catalogue.h"
#include "util/text_format.h"

namespace cogform {
namespace {

std::string Code(const std::string& s) { return "`" + s + "`"; }

// Each name in code style, joined with ", ".
template <typename List, typename Name>
std::string Listed(const List& items, Name name) {
  std::vector<std::string> names;
  for (const auto& item : items) names.push_back(Code(name(item)));
  return JoinWords(names);
}

std::string AtColumn(const ConnectionRule& rule) {
  AtValues at = AtValuesOf(rule);
  if (at.given.empty()) return "none";
  return Listed(at.given, [](const std::string& v) { return v; }) + (at.none ? ", or none" : "");
}

}  // namespace

std::string ComponentTableMarkdown() {
  std::string out = "| type | scalars | proxy for collision and containment | notes |\n|---|---|---|---|\n";
  for (const auto& k : AllKinds()) {
    std::string scalars = k.scalars.empty() ? "none" : Listed(k.scalars, [](const char* s) { return std::string(s); });
    if (*k.scalar_notes) scalars += std::string(" (") + k.scalar_notes + ")";
    out += "| " + Code(k.name) + " | " + scalars + " | " + k.proxy_words + " | " + k.notes + " |\n";
  }
  return out;
}

std::string ConnectionTableMarkdown() {
  std::string out = "| type | a | b | `at` | constraints | motion |\n|---|---|---|---|---|---|\n";
  auto kind = [](ComponentKind k) { return std::string(KindInfo(k).name); };
  for (const auto& r : ConnectionRules())
    out += std::string("| ") + ConnectionTypeName(r.type) + " | " + Listed(r.a, kind) + " | " + Listed(r.b, kind) + " | " +
           AtColumn(r) + " | " + r.constraints + " | " + TurnTransferWords(r.turn) + " |\n";
  return out;
}

}  // namespace cogform
