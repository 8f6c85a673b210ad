#pragma once
// A strict command-line flag parser: a table of flags, each with the text of what it allows.
// "--flag value" and "--flag=value"; every flag at most once; every error one line that names
// the flag and what is allowed.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "strict_number.hpp"

namespace dipole::app {

enum class parse_status { run, help, version, error };

struct parse_outcome {
  parse_status status = parse_status::run;
  std::string message;  ///< one line, for parse_status::error
};

enum class bound { open, closed };

/// One flag: its name, whether it takes a value, what it allows (for messages and --help), and
/// how to store a value. store() returns an empty string or the reason the value is refused
/// ("is not a finite number", "is out of range").
struct flag {
  std::string name;
  bool takes_value = true;
  std::string allowed;
  std::function<std::string(std::string_view)> store;
};

/// A real number in a range, stored into `dst` (a double or an optional<double>).
template <class Dst>
flag real_flag(std::string name, const char* unit, double lo, bound lo_kind, double hi,
               bound hi_kind, Dst& dst) {
  std::string allowed = shortest(lo) + (lo_kind == bound::open ? " < X " : " <= X ") +
                        (hi_kind == bound::open ? "< " : "<= ") + shortest(hi) + " (" + unit + ")";
  return {std::move(name), true, std::move(allowed), [=, &dst](std::string_view text) {
            double v = 0;
            if (!parse_finite_double(text, v)) return std::string("is not a finite number");
            const bool lo_ok = lo_kind == bound::open ? v > lo : v >= lo;
            const bool hi_ok = hi_kind == bound::open ? v < hi : v <= hi;
            if (!(lo_ok && hi_ok)) return std::string("is out of range");
            dst = v;
            return std::string();
          }};
}

/// An integer in [lo, hi].
inline flag integer_flag(std::string name, const char* unit, std::int64_t lo, std::int64_t hi,
                         std::int64_t& dst) {
  std::string allowed =
      "an integer " + std::to_string(lo) + " <= N <= " + std::to_string(hi) + " (" + unit + ")";
  return {std::move(name), true, std::move(allowed), [=, &dst](std::string_view text) {
            std::int64_t v = 0;
            if (!parse_integer(text, v)) return std::string("is not an integer");
            if (v < lo || v > hi) return std::string("is out of range");
            dst = v;
            return std::string();
          }};
}

/// One word of a fixed list.
inline flag choice_flag(std::string name, std::vector<std::string> choices, std::string& dst) {
  std::string allowed = "one of";
  for (std::size_t k = 0; k < choices.size(); ++k) allowed += (k ? ", " : " ") + choices[k];
  return {std::move(name), true, std::move(allowed), [choices, &dst](std::string_view text) {
            for (const auto& c : choices)
              if (text == c) {
                dst = c;
                return std::string();
              }
            return std::string("is not a known choice");
          }};
}

/// Any non-empty text (a path).
inline flag text_flag(std::string name, std::string allowed, std::string& dst) {
  return {std::move(name), true, std::move(allowed), [&dst](std::string_view text) {
            if (text.empty()) return std::string("is empty");
            dst = std::string(text);
            return std::string();
          }};
}

/// A switch without a value.
inline flag switch_flag(std::string name, bool& dst) {
  return {std::move(name), false, "no value", [&dst](std::string_view) {
            dst = true;
            return std::string();
          }};
}

/// Parses argv[1..] against `flags`. `aliases` maps short names ("-o") to flag names.
/// --help/-h and --version are recognised anywhere.
inline parse_outcome parse_flags(int argc, const char* const* argv, const std::vector<flag>& flags,
                                 const std::vector<std::pair<std::string, std::string>>& aliases,
                                 std::vector<std::string>& given) {
  auto error = [](std::string text) { return parse_outcome{parse_status::error, std::move(text)}; };
  for (int k = 1; k < argc; ++k) {
    const std::string_view arg = argv[k] ? argv[k] : "";
    if (arg == "--help" || arg == "-h") return {parse_status::help, {}};
    if (arg == "--version") return {parse_status::version, {}};

    std::string_view name = arg;
    std::optional<std::string_view> value;
    bool aliased = false;
    for (const auto& [alias, target] : aliases)
      if (arg == alias) {
        name = target;
        aliased = true;
      }
    if (!aliased) {
      if (arg.size() <= 2 || arg.substr(0, 2) != "--")
        return error("unexpected argument '" + printable(arg) + "'; see --help");
      const auto eq = arg.find('=');
      if (eq != std::string_view::npos) {
        name = arg.substr(0, eq);
        value = arg.substr(eq + 1);
      }
    }
    const flag* f = nullptr;
    for (const auto& candidate : flags)
      if (name == candidate.name) f = &candidate;
    if (!f) return error("unknown option '" + printable(name) + "'; see --help");
    for (const auto& g : given)
      if (g == f->name) return error(f->name + " is given twice; allowed: once");
    given.push_back(f->name);

    if (!f->takes_value) {
      if (value) return error(f->name + " takes no value; allowed: " + f->name + " alone");
      f->store({});
      continue;
    }
    if (!value) {
      // A following "--word" is the next flag, not this one's value ("--flag=--x" passes one).
      const bool next_is_flag =
          k + 1 < argc && argv[k + 1] && std::string_view(argv[k + 1]).substr(0, 2) == "--";
      if (k + 1 >= argc || !argv[k + 1] || next_is_flag)
        return error(f->name + " needs a value; allowed: " + f->allowed);
      value = std::string_view(argv[++k]);
    }
    const std::string why = f->store(*value);
    if (!why.empty())
      return error(f->name + ": '" + printable(*value) + "' " + why + "; allowed: " + f->allowed);
  }
  return {};
}

/// True if `name` was given on the command line.
inline bool was_given(const std::vector<std::string>& given, std::string_view name) {
  for (const auto& g : given)
    if (g == name) return true;
  return false;
}

}  // namespace dipole::app
