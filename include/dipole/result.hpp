#pragma once
// The library's one result type: a value, or why there is none (docs/style.md, "Results and
// errors"). Every factory and every fallible call returns a result<Value, Error>; Error is a
// struct with `problem` (an enum whose none means success) and ok(), worded by to_string(problem)
// or, where it carries more (a field, a value, an index), by message(error). No conversion to
// bool anywhere: callers write `if (!r.ok())`.

namespace dipole {

template <class Value, class Error>
struct result {
  Value value{};  ///< meaningful only if ok()
  Error error{};

  constexpr bool ok() const noexcept { return error.ok(); }
  constexpr const Error& status() const noexcept { return error; }
};

}  // namespace dipole
