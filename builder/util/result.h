#pragma once
// A value or the reason there is none, for every stage of the builder. Algorithms return this
// instead of throwing or asserting, so bad input (degenerate triangles, wrong topology) becomes
// a message the CLI can print with the file and instance it came from. `code` says what kind
// of failure it is, so a caller decides by a typed field, never by parsing the message.
#include <string>
#include <utility>

namespace isoquad {

enum class ErrorCode {
  None,           // success
  Failed,         // the computation failed; `error` says why
  NotApplicable,  // the input is outside what this construction handles (a caller may try another)
};

template <class T>
struct Result {
  T value = T();
  std::string error;  // empty when the value is valid
  ErrorCode code = ErrorCode::None;

  bool ok() const { return code == ErrorCode::None && error.empty(); }
  explicit operator bool() const { return ok(); }

  static Result success(T v) {
    Result r;
    r.value = std::move(v);
    return r;
  }
  static Result failure(std::string why, ErrorCode code = ErrorCode::Failed) {
    Result r;
    r.error = std::move(why);
    r.code = code;
    return r;
  }
};

// The outcome of a step that returns no value: Status::success({}) or Status::failure(why).
struct Done {};
using Status = Result<Done>;

}  // namespace isoquad
