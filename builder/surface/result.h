#pragma once
// A value or the reason there is none. Surface algorithms return this instead of throwing or
// asserting, so bad input (degenerate triangles, wrong topology) becomes a message the CLI
// can print with the file and instance it came from.
#include <string>
#include <utility>

namespace isoquad {

template <class T>
struct Result {
  T value = T();
  std::string error;  // empty when the value is valid

  bool ok() const { return error.empty(); }
  explicit operator bool() const { return ok(); }

  static Result success(T v) {
    Result r;
    r.value = std::move(v);
    return r;
  }
  static Result failure(std::string why) {
    Result r;
    r.error = std::move(why);
    return r;
  }
};

}  // namespace isoquad
