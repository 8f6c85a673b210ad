#pragma once
// What the MEX gateways (dipole_orbit_field.cpp, dipole_field.cpp, dipole_track.cpp) share: the
// refusal of an argument (an identifier and one line naming it), the readers of MATLAB/Octave
// values into C++ ones, and the times. MEX API only (mex.h: the same in MATLAB and Octave).
//
// Errors: no mexErrMsgIdAndTxt while C++ objects are alive (MATLAB may unwind the gateway
// without running destructors). A refusal is thrown as mex_error, caught by run_gateway() at
// the top, copied to a stack buffer, and reported after every C++ object is gone.
#include <mex.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <limits>
#include <new>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dipole/instant.hpp"
#include "dipole/io/named.hpp"
#include "dipole/io/request.hpp"
#include "dipole/io/shortest_double.hpp"
#include "dipole/trajectory_field.hpp"

namespace dipole::mex {

/// The identifiers of the refusals (documented in each function's help).
inline constexpr const char* bad_argument = "dipole:badArgument";  ///< a value, type or shape
inline constexpr const char* bad_input = "dipole:badInput";        ///< a file or TLE's content
inline constexpr const char* sgp4_failed = "dipole:sgp4";          ///< the propagation fails
inline constexpr const char* out_of_model = "dipole:outOfModel";   ///< a time the model refuses

struct mex_error {
  const char* id;
  std::string text;
};

[[noreturn]] inline void fail(const char* id, std::string text) {
  throw mex_error{id, std::move(text)};
}

/// Runs `body`; a refusal (or an allocation failure) becomes mexErrMsgIdAndTxt once `body`'s
/// objects are destroyed.
template <class Body>
void run_gateway(Body&& body) {
  char id[64] = "";
  char text[2048] = "";
  try {
    body();
    return;
  } catch (const mex_error& e) {
    std::snprintf(id, sizeof id, "%s", e.id);
    std::snprintf(text, sizeof text, "%s", e.text.c_str());
  } catch (const std::bad_alloc&) {
    std::snprintf(id, sizeof id, "%s", "dipole:outOfMemory");
    std::snprintf(text, sizeof text, "%s", "out of memory");
  }
  mexErrMsgIdAndTxt(id, "%s", text);
}

/// A refused request, worded with this interface's names (`names`; the members' otherwise).
template <class Field, std::size_t N, std::size_t M>
void check(const dipole::io::request_error<Field>& e, const dipole::io::named<Field> (&names)[N],
           const dipole::io::named<Field> (&members)[M]) {
  if (!e.ok()) fail(bad_argument, dipole::io::message(e, names, members));
}

inline bool is_real_double(const mxArray* a) {
  return mxIsDouble(a) && !mxIsComplex(a) && !mxIsSparse(a);
}

/// A real double scalar.
inline double scalar_of(const mxArray* a, const std::string& name) {
  if (!is_real_double(a) || mxGetNumberOfElements(a) != 1)
    fail(bad_argument, name + ": must be a real double scalar");
  return mxGetScalar(a);
}

/// A real double scalar with an integer value in [lo, hi].
inline std::int64_t integer_of(const mxArray* a, const std::string& name, std::int64_t lo,
                               std::int64_t hi) {
  const double v = scalar_of(a, name);
  if (!(v == std::floor(v)) || !(v >= double(lo) && v <= double(hi)))
    fail(bad_argument, name + ": '" + dipole::io::shortest(v) +
                           "' is not an integer in range; allowed: an integer " +
                           std::to_string(lo) + " <= N <= " + std::to_string(hi));
  return std::int64_t(v);
}

/// A logical scalar, or a real double 0 or 1.
inline bool flag_of(const mxArray* a, const std::string& name) {
  if (mxIsLogical(a) && mxGetNumberOfElements(a) == 1) return *mxGetLogicals(a);
  if (is_real_double(a) && mxGetNumberOfElements(a) == 1) {
    const double v = mxGetScalar(a);
    if (v == 0 || v == 1) return v == 1;
  }
  fail(bad_argument, name + ": must be true or false (a logical scalar, or 0 or 1)");
}

/// A char row vector (or a MATLAB string scalar).
inline std::string text_of(const mxArray* a, const std::string& name) {
  mxArray* converted = nullptr;
  if (mxIsClass(a, "string") && mxGetNumberOfElements(a) == 1) {  // MATLAB only
    mxArray* in = const_cast<mxArray*>(a);
    if (mexCallMATLAB(1, &converted, 1, &in, "char") == 0) a = converted;
  }
  if (!mxIsChar(a) || (mxGetM(a) > 1) || mxGetNumberOfDimensions(a) > 2)
    fail(bad_argument, name + ": must be a character vector");
  char* s = mxArrayToString(a);
  if (!s) fail(bad_argument, name + ": must be a character vector");
  std::string out(s);
  mxFree(s);
  if (converted) mxDestroyArray(converted);
  return out;
}

/// The value a word of `table` names, or the refusal naming `name`, as the flags word it.
template <class E, std::size_t N>
E word_of(const dipole::io::named<E> (&table)[N], const mxArray* a, const std::string& name) {
  const std::string word = text_of(a, name);
  if (const std::optional<E> v = dipole::io::value_named(table, word)) return *v;
  std::string allowed;
  for (const auto& n : table) allowed += (allowed.empty() ? " " : ", ") + std::string(n.name);
  fail(bad_argument, name + ": '" + dipole::io::printable(word) +
                         "' is not a known choice; allowed: one of" + allowed);
}

/// The fields of an options struct (a 1x1 struct, or [] for none), each handed to `take`
/// (name, value), which returns false for a name it does not know: then the refusal lists
/// `known`.
template <class Take>
void for_each_option(const mxArray* opts, const std::string& name, const char* known, Take take) {
  if (!opts || mxIsEmpty(opts)) return;
  if (!mxIsStruct(opts) || mxGetNumberOfElements(opts) != 1)
    fail(bad_argument, name + ": must be a 1x1 struct of options");
  const int fields = mxGetNumberOfFields(opts);
  for (int k = 0; k < fields; ++k) {
    const std::string field = mxGetFieldNameByNumber(opts, k);
    const mxArray* v = mxGetFieldByNumber(opts, 0, k);
    if (!v) continue;
    if (!take(field, v))
      fail(bad_argument, name + "." + field + ": not an option; allowed: " + known);
  }
}

// ---- times ---------------------------------------------------------------------------------

/// MATLAB datenum of 1970-01-01 (datenum(1970, 1, 1)).
inline constexpr double datenum_of_unix_epoch = 719529.0;
/// A time value below this is a decimal year, from it on a datenum (datenum 1e5 is in the
/// year 273, decimal years of the models are 1900 to 2035).
inline constexpr double datenum_threshold = 1e5;

/// Unix ns (UTC days of 86400 s) of a datenum, rounded to the millisecond: a datenum near the
/// present is a multiple of 2^-33 day (10 us), so datenum(y, mo, d, h, mi, s) is off its time
/// by up to 5 us; the millisecond gives back every time written to the millisecond exactly.
/// The day count's difference is exact (Sterbenz, for dates from 1700 to 2700).
inline std::int64_t unix_ns_of_datenum(double d) {
  return std::llround((d - datenum_of_unix_epoch) * 86400e3) * 1'000'000;
}

/// A MATLAB datetime array as posixtime seconds (UTC; MATLAB only: Octave has no datetime).
/// The caller owns the result.
inline mxArray* posix_seconds_of_datetime(const mxArray* a, const std::string& name) {
  mxArray* in = const_cast<mxArray*>(a);
  mxArray* out = nullptr;
  if (mexCallMATLAB(1, &out, 1, &in, "posixtime") != 0 || !out || !is_real_double(out))
    fail(bad_argument, name + ": a datetime that posixtime() cannot convert");
  return out;
}

/// The exact instant of a Unix time in ns, or a refusal naming `where`.
inline dipole::tai_instant instant_of_unix(std::int64_t ns, const std::string& where) {
  dipole::tai_instant t;
  if (!dipole::instant_of_unix_ns(ns, t))
    fail(bad_argument, where + " is before 1972-01-01; allowed: UTC times from 1972 (the " +
                           "leap-second table's start)");
  return t;
}

/// The decimal year the trajectory code gives a UTC instant (instant_from_tai: leap years
/// and leap seconds counted).
inline double decimal_year_of(const dipole::tai_instant& t, const std::string& where) {
  const dipole::sample_instant si = dipole::instant_from_tai(t, dipole::earth_orientation_inputs{});
  if (!si.ok())
    fail(bad_argument, where + ": the time is refused: " + dipole::to_string(si.error.field) + " " +
                           dipole::to_string(si.error.problem));
  return si.decimal_year;
}

/// "name(k)" with MATLAB's 1-based index.
inline std::string element_name(const std::string& name, std::size_t k) {
  return name + "(" + std::to_string(k + 1) + ")";
}

}  // namespace dipole::mex
