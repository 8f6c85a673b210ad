#pragma once
// What a job's request (csv_request.hpp, field_request.hpp, track_request.hpp) says when it is
// refused: the problem, the fields it is about, and one line of text with a place for each
// field's name. The request knows its fields, not how a caller spells them: the command line
// names a field by its flag (--r0-km), Python by its argument (r0_km), C++ by the member
// (radius_m). message() puts in the names of one such table (docs/style.md, "Requests").

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "dipole/io/flag_parser.hpp"
#include "dipole/io/named.hpp"
#include "dipole/io/strict_number.hpp"
#include "dipole/params.hpp"

namespace dipole::io {

enum class request_problem {
  none,
  not_finite,    ///< a number that is NaN or infinite
  out_of_range,  ///< a value outside its field's range
  combination,   ///< fields that do not go together, or one that needs another
  model_range,   ///< a year or degree outside the chosen model's own range
  parameters,    ///< the physical parameters the fields give are refused by the core
};

/// Why a request is refused. `text` holds "{0}", "{1}", ... where the names of fields[0],
/// fields[1], ... go; message() fills them in.
template <class Field>
struct request_error {
  request_problem problem = request_problem::none;
  std::vector<Field> fields;
  std::string text;

  bool ok() const noexcept { return problem == request_problem::none; }
};

/// The error of `problem` about `fields`, worded by `text`.
template <class Field>
request_error<Field> refuse(request_problem problem, std::initializer_list<Field> fields,
                            std::string text) {
  return {problem, std::vector<Field>(fields), std::move(text)};
}

/// The one line of `e` with each field named as `names` names it (a flag table, Python's
/// argument names or the members'); a field no table names keeps its placeholder.
template <class Field, std::size_t N>
std::string message(const request_error<Field>& e, const named<Field> (&names)[N]) {
  return message(e, names, names);
}

/// As above, a field that `names` lacks named by `fallback` (the members' names, say).
template <class Field, std::size_t N, std::size_t M>
std::string message(const request_error<Field>& e, const named<Field> (&names)[N],
                    const named<Field> (&fallback)[M]) {
  std::string out;
  const std::string& t = e.text;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] == '{' && k + 2 < t.size() && t[k + 1] >= '0' && t[k + 1] <= '9' && t[k + 2] == '}') {
      const auto index = std::size_t(t[k + 1] - '0');
      const char* name = nullptr;
      if (index < e.fields.size()) {
        name = name_of(names, e.fields[index]);
        if (!name) name = name_of(fallback, e.fields[index]);
      }
      if (name) {
        out += name;
        k += 2;
        continue;
      }
    }
    out += t[k];
  }
  return out;
}

/// A real field's range, in the request's (SI) unit: the flag parser's wording of it.
struct real_range {
  double lo;
  bound lo_kind;
  double hi;
  bound hi_kind;
  std::string unit;

  bool holds(double v) const noexcept { return detail::in_range(v, lo, lo_kind, hi, hi_kind); }
  std::string text() const { return range_text(lo, lo_kind, hi, hi_kind, unit); }
};

/// An integer field's range.
struct integer_range {
  std::int64_t lo, hi;
  std::string unit;

  bool holds(std::int64_t v) const noexcept { return v >= lo && v <= hi; }
  std::string text() const { return integer_range_text(lo, hi, unit); }
};

/// `v` of `field` checked against `range`, worded as the flag parser words a refused value.
template <class Field>
bool check_range(Field field, double v, const real_range& range, request_error<Field>& e) {
  if (range.holds(v)) return true;
  const bool finite = v - v == 0;
  e = refuse(finite ? request_problem::out_of_range : request_problem::not_finite, {field},
             "{0}: '" + shortest(v) + "' " +
                 (finite ? "is out of range" : "is not a finite number") +
                 "; allowed: " + range.text());
  return false;
}
template <class Field>
bool check_range(Field field, std::int64_t v, const integer_range& range, request_error<Field>& e) {
  if (range.holds(v)) return true;
  e = refuse(request_problem::out_of_range, {field},
             "{0}: '" + std::to_string(v) + "' is out of range; allowed: " + range.text());
  return false;
}

/// A flag of a field whose unit the flag shares: its range is the field's.
template <class Dst>
flag real_flag(std::string name, const real_range& range, Dst& dst) {
  return real_flag(std::move(name), range.unit, range.lo, range.lo_kind, range.hi, range.hi_kind,
                   dst);
}
template <class Dst>
flag integer_flag(std::string name, const integer_range& range, Dst& dst) {
  return integer_flag(std::move(name), range.unit, range.lo, range.hi, dst);
}

/// The edges' units to the request's: degrees to radians, km to metres (the command line's and
/// Python's conversion, one rounding each).
inline double rad_of_deg(double deg) noexcept { return deg_to_rad<double>(deg); }
inline double m_of_km(double km) noexcept { return km * 1000.0; }

/// The output formats of the table writers.
enum class table_format { csv, npy };

/// The --format words, in --help order.
inline constexpr named<table_format> table_format_names[] = {{"csv", table_format::csv},
                                                             {"npy", table_format::npy}};

}  // namespace dipole::io
