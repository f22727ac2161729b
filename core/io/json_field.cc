#include "io/json_field.h"

#include <cmath>

namespace cogform {

using nlohmann::json;

namespace {

const json& Null() {
  static const json null;
  return null;
}

}  // namespace

std::string QuoteJson(const json& j) {
  constexpr size_t kMaxChars = 60;
  if (j.is_array()) return j.empty() ? "[]" : "an array of " + std::to_string(j.size()) + (j.size() == 1 ? " value" : " values");
  if (j.is_object()) return j.empty() ? "{}" : "an object of " + std::to_string(j.size()) + (j.size() == 1 ? " member" : " members");
  if (j.is_string()) {
    const std::string& s = j.get_ref<const std::string&>();
    if (s.size() <= kMaxChars) return json(s).dump(-1, ' ', false, json::error_handler_t::replace);
    // Cut on a character boundary, so the quotation stays valid UTF-8.
    size_t cut = kMaxChars;
    while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
    return json(s.substr(0, cut)).dump(-1, ' ', false, json::error_handler_t::replace) + "...";
  }
  return j.dump();  // a number, true, false or null: short
}

JsonField::JsonField(const json& root, std::string source, std::string path)
    : value_(&root), source_(std::move(source)), path_(std::move(path)) {}

JsonField::JsonField(const json* value, std::string source, std::string path, std::string parent_problem)
    : value_(value), source_(std::move(source)), path_(std::move(path)), parent_problem_(std::move(parent_problem)) {}

JsonField JsonField::Child(const json* value, std::string path, bool parent_ok, const char* expected) const {
  std::string problem;
  if (!parent_ok) {
    if (!parent_problem_.empty()) problem = parent_problem_;  // the first wrong type up the path
    else if (has_value()) problem = source_ + ": " + this->path() + ": expected " + expected + ", got " + QuoteJson(*value_);
  }
  return JsonField(value, source_, std::move(path), std::move(problem));
}

JsonField JsonField::operator[](const std::string& key) const {
  std::string path = path_.empty() ? key : path_ + "." + key;
  if (!is_object()) return Child(nullptr, std::move(path), false, "an object");
  auto it = value_->find(key);
  return Child(it == value_->end() ? nullptr : &*it, std::move(path), true, "");
}

JsonField JsonField::operator[](size_t index) const {
  std::string path = (path_.empty() ? std::string("$") : path_) + "[" + std::to_string(index) + "]";
  if (!is_array()) return Child(nullptr, std::move(path), false, "an array");
  return Child(index < value_->size() ? &(*value_)[index] : nullptr, std::move(path), true, "");
}

size_t JsonField::size() const { return is_array() || is_object() ? value_->size() : 0; }

std::vector<std::pair<std::string, JsonField>> JsonField::Members() const {
  std::vector<std::pair<std::string, JsonField>> out;
  if (!is_object()) return out;
  for (auto it = value_->begin(); it != value_->end(); ++it)
    out.emplace_back(it.key(), Child(&*it, path_.empty() ? it.key() : path_ + "." + it.key(), true, ""));
  return out;
}

Error JsonField::Fail(const std::string& what) const { return MakeError(source_ + ": " + path() + ": " + what); }

Error JsonField::Missing(const std::string& what) const {
  if (!parent_problem_.empty()) return MakeError(parent_problem_);
  return Fail("missing " + what);
}

Result<double> JsonField::Number() const {
  if (!has_value()) return Missing("number");
  if (!value_->is_number()) return Fail("expected a number, got " + QuoteJson(*value_));
  double v = value_->get<double>();
  if (!std::isfinite(v)) return Fail("the number is not finite");
  return v;
}

Result<double> JsonField::NumberOr(double fallback) const {
  if (!has_value() && parent_problem_.empty()) return fallback;
  return Number();
}

Result<long long> JsonField::Integer(long long lo, long long hi) const {
  const std::string range = "a whole number from " + std::to_string(lo) + " to " + std::to_string(hi);
  if (!has_value()) return Missing(range);
  // Compared as a double first: an integer past 2^63 or a float like 1e300 must not wrap.
  if (!value_->is_number()) return Fail("expected " + range + ", got " + QuoteJson(*value_));
  const double v = value_->get<double>();
  if (!std::isfinite(v) || v != std::floor(v) || v < static_cast<double>(lo) || v > static_cast<double>(hi))
    return Fail("expected " + range + ", got " + QuoteJson(*value_));
  if (value_->is_number_unsigned()) return static_cast<long long>(value_->get<unsigned long long>());
  if (value_->is_number_integer()) return value_->get<long long>();
  return static_cast<long long>(v);
}

Result<std::string> JsonField::String() const {
  if (!has_value()) return Missing("string");
  if (!value_->is_string()) return Fail("expected a string, got " + QuoteJson(*value_));
  return value_->get<std::string>();
}

Result<std::string> JsonField::StringOr(std::string fallback) const {
  if (!has_value() && parent_problem_.empty()) return fallback;
  return String();
}

Result<bool> JsonField::Bool() const {
  if (!has_value()) return Missing("true or false");
  if (!value_->is_boolean()) return Fail("expected true or false, got " + QuoteJson(*value_));
  return value_->get<bool>();
}

Result<bool> JsonField::BoolOr(bool fallback) const {
  if (!has_value() && parent_problem_.empty()) return fallback;
  return Bool();
}

Result<Eigen::Vector3d> JsonField::Vector3() const {
  if (!has_value()) return Missing("[x, y, z]");
  if (!value_->is_array()) return Fail("expected [x, y, z], got " + QuoteJson(*value_));
  if (value_->size() != 3) return Fail("expected 3 numbers, got " + std::to_string(value_->size()));
  Eigen::Vector3d v;
  for (size_t k = 0; k < 3; ++k) {
    auto n = (*this)[k].Number();
    if (!n) return n.error();
    v[static_cast<int>(k)] = *n;
  }
  return v;
}

Status JsonField::Object(const std::string& what) const {
  if (!parent_problem_.empty() && !has_value()) return MakeError(parent_problem_);
  if (!is_object()) return Fail(what + (has_value() ? ", got " + QuoteJson(*value_) : std::string(", and it is missing")));
  return Ok{};
}

Status JsonField::Array(const std::string& what) const {
  if (!parent_problem_.empty() && !has_value()) return MakeError(parent_problem_);
  if (!is_array()) return Fail(what + (has_value() ? ", got " + QuoteJson(*value_) : std::string(", and it is missing")));
  return Ok{};
}

const json& JsonField::raw() const { return value_ ? *value_ : Null(); }

}  // namespace cogform
