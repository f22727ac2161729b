// The one way the loaders read parsed JSON: a value with the file and the JSON path that name
// it in messages ("t.json: components[2].radius: expected a number, got \"12\"").
//
// Nothing here throws. A missing member, a value of the wrong type, a whole number out of its
// range or a number that is not finite is an Error with the path. Members of something that is
// not an object (or elements of something that is not an array) are absent, and reading them
// reports the parent's type at the parent's path. Bad values are quoted briefly and without
// recursion, so a value nested 100,000 arrays deep costs no stack.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "util/result.h"

namespace cogform {

class JsonField {
 public:
  // The whole document (its path is "$" in messages), or a value kept from one at `path`.
  JsonField(const nlohmann::json& root, std::string source, std::string path = "");

  const std::string& source() const { return source_; }
  // "$" for the root, else "a.b[2].c".
  std::string path() const { return path_.empty() ? "$" : path_; }
  // Present in the file and not null.
  bool has_value() const { return value_ != nullptr && !value_->is_null(); }
  bool is_object() const { return value_ != nullptr && value_->is_object(); }
  bool is_array() const { return value_ != nullptr && value_->is_array(); }
  bool is_number() const { return value_ != nullptr && value_->is_number(); }
  bool is_string() const { return value_ != nullptr && value_->is_string(); }
  // Whether an object has this member (null counts as given).
  bool contains(const std::string& key) const { return is_object() && value_->contains(key); }

  // A member or an element; absent (has_value() false) when there is none.
  JsonField operator[](const std::string& key) const;
  JsonField operator[](const char* key) const { return (*this)[std::string(key)]; }
  JsonField operator[](size_t index) const;
  JsonField operator[](int index) const { return (*this)[static_cast<size_t>(index)]; }  // a negative one is absent
  // The elements of an array or the members of an object; 0 for anything else.
  size_t size() const;
  // The members of an object in the file's order of keys (sorted, as nlohmann keeps them).
  std::vector<std::pair<std::string, JsonField>> Members() const;

  Error Fail(const std::string& what) const;

  Result<double> Number() const;                  // finite
  Result<double> NumberOr(double fallback) const;  // fallback when absent or null
  // A whole number in [lo, hi]: 2.5, 1e300 or 2^40 are refused, never wrapped.
  Result<long long> Integer(long long lo, long long hi) const;
  Result<std::string> String() const;
  Result<std::string> StringOr(std::string fallback) const;
  Result<bool> Bool() const;
  Result<bool> BoolOr(bool fallback) const;
  Result<Eigen::Vector3d> Vector3() const;  // [x, y, z], each finite
  // Checks the type: an error saying `what` (e.g. "a component is an object with id, type, ...").
  Status Object(const std::string& what) const;
  Status Array(const std::string& what) const;
  // The same for an optional member: a missing or null one passes.
  Status ObjectIfGiven(const std::string& what) const { return has_value() ? Object(what) : Status(Ok{}); }
  Status ArrayIfGiven(const std::string& what) const { return has_value() ? Array(what) : Status(Ok{}); }

  // The value itself, for code that keeps a subtree whole (a session's design); null when absent.
  const nlohmann::json& raw() const;

 private:
  JsonField(const nlohmann::json* value, std::string source, std::string path, std::string parent_problem);
  JsonField Child(const nlohmann::json* value, std::string path, bool parent_ok, const char* expected) const;
  // The error for an absent value: the parent's wrong type if that is why, else "missing ...".
  Error Missing(const std::string& what) const;

  const nlohmann::json* value_;
  std::string source_;
  std::string path_;
  std::string parent_problem_;  // "a.b: expected an object, got 5" when a.b was not one
};

// A short quotation of a value for a message: scalars as written (strings cut at 60 characters),
// arrays and objects by their size. Recursion-free.
std::string QuoteJson(const nlohmann::json& j);

}  // namespace cogform
