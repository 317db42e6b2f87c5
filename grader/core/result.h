#pragma once
/// Result<T>: a value, or the diagnostics that explain why there is none.
/// Errors a user can cause (a bad shader, a bad rubric) travel as values, never as exceptions.

#include <cassert>
#include <utility>
#include <variant>

#include "grader/core/diagnostic.h"

namespace grader {

/// The failure side of a Result: one or more diagnostics, at least one of them an error.
struct Failure {
  Diagnostics diagnostics;
};

inline Failure fail(std::string message, SourceLocation where = {}, std::string hint = {}) {
  return Failure{{Diagnostic{Severity::Error, std::move(where), std::move(message), std::move(hint)}}};
}

template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}            // NOLINT(google-explicit-constructor)
  Result(Failure failure) : state_(std::move(failure)) {}  // NOLINT(google-explicit-constructor)

  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }

  T& value() & { assert(ok()); return std::get<T>(state_); }
  const T& value() const& { assert(ok()); return std::get<T>(state_); }
  T&& value() && { assert(ok()); return std::get<T>(std::move(state_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  const Failure& failure() const { assert(!ok()); return std::get<Failure>(state_); }
  const Diagnostics& diagnostics() const { return failure().diagnostics; }

 private:
  std::variant<T, Failure> state_;
};

/// Result of an operation with no value.
struct Done {};
using Status = Result<Done>;
inline Status success() { return Done{}; }

}  // namespace grader
