// The one result type of cogform_core. An expected failure (bad file, open mesh, infeasible
// drag) is returned as an Error that names what is wrong and where; a broken invariant is a bug
// and aborts through COGFORM_CHECK instead.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace cogform {

struct Error {
  std::string message;  // one line: what is wrong and where (file:line, JSON path, ...)
};

template <typename T>
class Result {
 public:
  Result(T value) : data_(std::move(value)) {}        // NOLINT: implicit by design
  Result(Error error) : data_(std::move(error)) {}    // NOLINT: implicit by design
  bool ok() const { return std::holds_alternative<T>(data_); }
  explicit operator bool() const { return ok(); }
  const T& value() const& { return std::get<T>(data_); }
  T& value() & { return std::get<T>(data_); }
  T&& value() && { return std::get<T>(std::move(data_)); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }
  const T& operator*() const { return value(); }
  T& operator*() { return value(); }
  const Error& error() const { return std::get<Error>(data_); }

 private:
  std::variant<T, Error> data_;
};

// For operations that return nothing on success.
struct Ok {};
using Status = Result<Ok>;

inline Error MakeError(std::string message) { return Error{std::move(message)}; }

[[noreturn]] inline void CheckFailed(const char* file, int line, const char* expr) {
  std::fprintf(stderr, "cogform: internal error at %s:%d: %s\n", file, line, expr);
  std::abort();
}

}  // namespace cogform

#define COGFORM_CHECK(expr) \
  ((expr) ? (void)0 : ::cogform::CheckFailed(__FILE__, __LINE__, #expr))

// `COGFORM_TRY_ASSIGN(x, expr);` sets x to the value of the Result expr, or returns its error.
#define COGFORM_TRY_ASSIGN(lhs, expr) COGFORM_TRY_ASSIGN_IMPL(lhs, expr, COGFORM_CONCAT(cogform_result_, __LINE__))
#define COGFORM_TRY_ASSIGN_IMPL(lhs, expr, tmp) \
  auto tmp = (expr);                            \
  if (!tmp) return tmp.error();                 \
  lhs = std::move(*tmp)
#define COGFORM_CONCAT(a, b) COGFORM_CONCAT_INNER(a, b)
#define COGFORM_CONCAT_INNER(a, b) a##b
