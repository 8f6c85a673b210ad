#pragma once
// The spherical-harmonic models the apps offer by name (--model igrf|wmm, --compare-model), and
// the texts their messages state. Every number comes from the coefficient set, never a literal.

#include <algorithm>
#include <string>
#include <string_view>

#include "dipole/igrf_coefficients.hpp"
#include "dipole/io/named.hpp"
#include "dipole/io/request.hpp"
#include "dipole/io/strict_number.hpp"
#include "dipole/wmm2025.hpp"
#if defined(DIPOLE_HAS_WMMHR2025)
#include "dipole/wmmhr2025.hpp"
#endif

namespace dipole::io {

/// A command-line model word and the set it names.
struct named_model_set {
  const char* word;
  const igrf_coefficient_set* set;
};

/// The sets the apps offer, in the order --help lists them (WMMHR2025 where built in: the
/// CMake option DIPOLE_WMMHR).
inline constexpr named_model_set model_sets[] = {{"igrf", &igrf14},
                                                 {"wmm", &wmm2025},
#if defined(DIPOLE_HAS_WMMHR2025)
                                                 {"wmmhr", &wmmhr2025}
#endif
};

/// Whether WMMHR2025 is built in (--model wmmhr).
inline constexpr bool wmmhr_built_in =
#if defined(DIPOLE_HAS_WMMHR2025)
    true;
#else
    false;
#endif

/// The models the apps offer: IGRF-14, its epoch dipole (degree 1), WMM2025, and WMMHR2025
/// where built in (a degree beyond the built-in series: the apps run it as a model file).
enum class model_kind { igrf, dipole, wmm, wmmhr };

/// The coefficient set a model synthesises (the dipole is IGRF-14's degree 1).
const igrf_coefficient_set& set_of(model_kind model) noexcept;

/// The model words Python's field() takes, with the model each names (no wmmhr yet: its
/// degree needs the run-time model path, which python/src/module.cpp does not take).
inline constexpr named<model_kind> model_kind_names[] = {
    {"igrf", model_kind::igrf}, {"dipole", model_kind::dipole}, {"wmm", model_kind::wmm}};

/// dipole-field's --model words, in --help order: model_kind_names and wmmhr where built in.
inline constexpr named<model_kind> field_model_names[] = {{"igrf", model_kind::igrf},
                                                          {"dipole", model_kind::dipole},
                                                          {"wmm", model_kind::wmm},
#if defined(DIPOLE_HAS_WMMHR2025)
                                                          {"wmmhr", model_kind::wmmhr}
#endif
};

/// Whether the model is a spherical-harmonic series (and so needs a series).
inline bool uses_series(model_kind model) noexcept { return model != model_kind::dipole; }

/// The models built in, for --help: "IGRF-14 (igrf), WMM2025 (wmm)".
std::string built_in_models_text();

/// What --model's help adds for wmmhr where it is built in (else nothing): "; wmmhr: WMMHR2025
/// (degree 133), in [2025, 2030]" and `note`.
std::string wmmhr_help(const std::string& note = "");

/// "[first, last]" of a set's decimal years.
inline std::string years_text(const igrf_coefficient_set& set) {
  const igrf_year_range y = allowed_years(set);
  return "[" + shortest(y.first_year) + ", " + shortest(y.last_year) + "]";
}

/// "[1, N]" of a set's degrees.
inline std::string degrees_text(const igrf_coefficient_set& set) {
  const igrf_degree_range d = allowed_degrees(set);
  return "[" + std::to_string(d.min_degree) + ", " + std::to_string(d.max_degree) + "]";
}

/// Every set's years, for a flag shared by the models: "igrf [1900, 2035], wmm [2025, 2030]".
std::string years_by_model_text();

/// Every set's degrees: "igrf [1, 13], wmm [1, 12]".
std::string degrees_by_model_text();

/// The widest span of years over the sets (what a shared flag accepts before the model is
/// known; the model's own range is checked after parsing).
igrf_year_range years_of_all_models() noexcept;

/// The highest degree over the sets.
int max_degree_of_all_models() noexcept;

/// The one-line reason a year or degree named `flag` (a flag, or a request's "{0}") is refused
/// for `set`, or empty:
/// "--epoch 2031: outside [2025, 2030], the decimal years of WMM2025".
std::string model_year_error(const char* flag, double year, const igrf_coefficient_set& set);
std::string model_degree_error(const char* flag, long long degree, const igrf_coefficient_set& set);

/// A request's max_degree (already in its flag's range) against its built-in model: the epoch
/// dipole has no degree to truncate, a series allows its own set's degrees. A model file's
/// degree is known once it is read, so with one nothing is refused here. False with `e` set.
template <class Field>
bool check_model_degree(int max_degree, model_kind model, const std::string& model_file,
                        Field degree_field, Field model_field, request_error<Field>& e) {
  if (!model_file.empty()) return true;
  if (model == model_kind::dipole) {
    e = refuse(request_problem::combination, {degree_field, model_field},
               "{0} applies to igrf and wmm; allowed: with {1} igrf or {1} wmm");
    return false;
  }
  std::string why = model_degree_error("{0}", max_degree, set_of(model));
  if (why.empty()) return true;
  e = refuse(request_problem::model_range, {degree_field}, std::move(why));
  return false;
}

}  // namespace dipole::io
