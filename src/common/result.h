#pragma once
// Creation that can fail returns a Result: either the value or the
// diagnostics that explain why, never a half-built object.
#include <cassert>
#include <optional>
#include <utility>

#include "common/diagnostic.h"

namespace swarmsim {

template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : value_(std::move(value)) {}
  Result(Diagnostics errors) : errors_(std::move(errors)) { assert(!errors_.empty()); }
  Result(Diagnostic error) : errors_{std::move(error)} {}

  bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }
  T& value() { assert(ok()); return *value_; }
  const T& value() const { assert(ok()); return *value_; }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() { return value(); }
  const T& operator*() const { return value(); }
  const Diagnostics& errors() const { return errors_; }

 private:
  std::optional<T> value_;
  Diagnostics errors_;
};

}  // namespace swarmsim
