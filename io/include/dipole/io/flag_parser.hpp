#pragma once
// A strict command-line flag parser: a table of flags, each with the text of what it allows and
// what --help says of it (usage.hpp generates the help from the same table, so the two cannot
// disagree). "--flag value" and "--flag=value"; every flag at most once (a repeated flag is an
// error, not "the last one wins": a second number is more likely a mistake than an intent);
// every error one line that names the flag and what is allowed.

#include <cctype>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "dipole/io/named.hpp"
#include "dipole/io/strict_number.hpp"

namespace dipole::io {

enum class parse_status { run, help, version, error };

struct parse_outcome {
  parse_status status = parse_status::run;
  std::string message;  ///< one line, for parse_status::error
};

enum class bound { open, closed };

/// One flag: its name, whether it takes a value, what it allows (for messages and --help), and
/// how to store a value. store() returns an empty string or the reason the value is refused
/// ("is not a finite number", "is out of range"). The rest is for --help: the value's
/// placeholder, a short alias, the heading it is listed under, what it means, and its default
/// (filled in from the destination's initial value by the makers below, where it has one).
struct flag {
  std::string name;
  bool takes_value = true;
  std::string allowed;
  std::function<std::string(std::string_view)> store;
  std::string value_name;    ///< "X", "N", "FILE": the placeholder in --help
  std::string short_name;    ///< e.g. "-o"; empty: none
  std::string section;       ///< the --help heading it is listed under
  std::string description;   ///< what it sets or does, for --help
  std::string default_text;  ///< shown as [default] in --help; empty: none shown
  /// What --help says of the flag; a non-empty `default_text` replaces the one taken from the
  /// destination's initial value.
  flag&& help(std::string what, std::string default_text_ = {}) && {
    description = std::move(what);
    if (!default_text_.empty()) default_text = std::move(default_text_);
    return std::move(*this);
  }
  /// The placeholder of the value in --help ("YEAR" instead of "X").
  flag&& value(std::string placeholder) && {
    value_name = std::move(placeholder);
    return std::move(*this);
  }
  /// A short alias ("-o") that the parser accepts and --help lists.
  flag&& alias(std::string short_alias) && {
    short_name = std::move(short_alias);
    return std::move(*this);
  }
};

/// A flag without its --help text yet.
flag make_flag(std::string name, bool takes_value, std::string allowed,
               std::function<std::string(std::string_view)> store, std::string value_name = {});

/// `flags`, each listed in --help under the heading `title`.
inline std::vector<flag> section(const std::string& title, std::vector<flag> flags) {
  for (auto& f : flags) f.section = title;
  return flags;
}

/// The sections of a table, in order, as one table.
std::vector<flag> flag_table(std::vector<std::vector<flag>> sections);

namespace detail {
inline std::string default_of(double v) { return shortest(v); }
inline std::string default_of(const std::optional<double>& v) {
  return v ? shortest(*v) : std::string();
}
}  // namespace detail

/// A real range as --help and every message state it: "lo < X <= hi (unit)".
inline std::string range_text(double lo, bound lo_kind, double hi, bound hi_kind,
                              const std::string& unit) {
  return shortest(lo) + (lo_kind == bound::open ? " < X " : " <= X ") +
         (hi_kind == bound::open ? "< " : "<= ") + shortest(hi) + " (" + unit + ")";
}
/// An integer range: "an integer lo <= N <= hi (unit)".
inline std::string integer_range_text(std::int64_t lo, std::int64_t hi, const std::string& unit) {
  return "an integer " + std::to_string(lo) + " <= N <= " + std::to_string(hi) + " (" + unit + ")";
}

namespace detail {
/// Whether v lies in the range (false for NaN).
bool in_range(double v, double lo, bound lo_kind, double hi, bound hi_kind) noexcept;

/// The store() of a real flag: the text parsed strictly, checked against the range, then put.
std::function<std::string(std::string_view)> real_store(double lo, bound lo_kind, double hi,
                                                        bound hi_kind,
                                                        const std::function<void(double)>& put);
}  // namespace detail

/// A real number in a range, stored into `dst` (a double or an optional<double>).
template <class Dst>
flag real_flag(std::string name, const std::string& unit, double lo, bound lo_kind, double hi,
               bound hi_kind, Dst& dst) {
  std::string allowed = range_text(lo, lo_kind, hi, hi_kind, unit);
  flag f = make_flag(std::move(name), true, std::move(allowed),
                     detail::real_store(lo, lo_kind, hi, hi_kind, [&dst](double v) { dst = v; }));
  f.value_name = "X";
  f.default_text = detail::default_of(dst);
  return f;
}

/// A real number in a range given in the flag's unit, stored into `dst` in the request's (SI)
/// unit as to_si(value) (degrees to radians, km to metres). No default is taken from `dst`
/// (it is in the other unit): help() states it. `dst`: a double or an optional<double>.
template <class Dst>
flag real_flag(std::string name, const std::string& unit, double lo, bound lo_kind, double hi,
               bound hi_kind, Dst& dst, double (*to_si)(double)) {
  flag f = make_flag(
      std::move(name), true, range_text(lo, lo_kind, hi, hi_kind, unit),
      detail::real_store(lo, lo_kind, hi, hi_kind, [&dst, to_si](double v) { dst = to_si(v); }));
  f.value_name = "X";
  return f;
}

/// An integer in [lo, hi].
flag integer_flag(std::string name, const std::string& unit, std::int64_t lo, std::int64_t hi,
                  std::int64_t& dst);

/// An integer in [lo, hi], stored into an optional (unset: not given).
template <class Int>
flag integer_flag(std::string name, const std::string& unit, std::int64_t lo, std::int64_t hi,
                  std::optional<Int>& dst) {
  flag f = make_flag(std::move(name), true, integer_range_text(lo, hi, unit),
                     [=, &dst](std::string_view text) {
                       std::int64_t v = 0;
                       if (!parse_integer(text, v)) return std::string("is not an integer");
                       if (v < lo || v > hi) return std::string("is out of range");
                       dst = Int(v);
                       return std::string();
                     });
  f.value_name = "N";
  return f;
}

/// One word of `table`, stored as the value it names (an enum, or an optional of one).
template <class E, std::size_t N, class Dst>
flag choice_flag(std::string name, const named<E> (&table)[N], Dst& dst) {
  std::string allowed = "one of";
  for (std::size_t k = 0; k < N; ++k) allowed += (k ? ", " : " ") + std::string(table[k].name);
  flag f =
      make_flag(std::move(name), true, std::move(allowed), [&table, &dst](std::string_view text) {
        const std::optional<E> v = value_named(table, text);
        if (!v) return std::string("is not a known choice");
        dst = *v;
        return std::string();
      });
  f.value_name = "WORD";
  if constexpr (std::is_same_v<Dst, E>) f.default_text = name_of(table, dst);
  return f;
}

/// Any non-empty text (a path).
flag text_flag(std::string name, std::string allowed, std::string& dst);

/// A switch without a value.
flag switch_flag(std::string name, bool& dst);

/// A switch without a value that sets `dst` to `value` (an enum: --geodetic sets the frame).
template <class E>
flag switch_flag(std::string name, E& dst, E value) {
  return make_flag(std::move(name), false, "no value", [&dst, value](std::string_view) {
    dst = value;
    return std::string();
  });
}

/// Parses argv[1..] against `flags`; a flag's short_name ("-o") is an alias of its name.
/// --help/-h and --version are recognised anywhere.
parse_outcome parse_flags(int argc, const char* const* argv, const std::vector<flag>& flags,
                          std::vector<std::string>& given);

/// True if `name` was given on the command line.
bool was_given(const std::vector<std::string>& given, std::string_view name);

}  // namespace dipole::io
