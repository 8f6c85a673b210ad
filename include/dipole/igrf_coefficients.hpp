#pragma once
// Spherical-harmonic coefficient sets (IGRF-14 today; WMM-style sets by the same struct), their
// validity rules and their time rule: what a model may be built for, and the Gauss coefficients
// at a decimal year.
//
// Conventions (docs/igrf-notes.md, "The model"; Alken et al., Earth Planets Space 73, 49, 2021):
// Schmidt semi-normalised coefficients g_n^m, h_n^m without the Condon-Shortley phase, tabulated
// in nT at equally spaced epochs, with a secular variation (SV) in nT/yr after the last epoch.

#include <cmath>
#include <type_traits>

#include "dipole/constants.hpp"
#include "dipole/detail/igrf14_coefficients.hpp"

namespace dipole {

/// A table of Gauss coefficients at equally spaced epochs, plus a secular variation (SV) after
/// the last epoch, with the validity rules that come with it. Sets are versioned by name
/// (docs/style.md, "Named sets"): a new model generation is a new object, never a changed one.
///
/// Every number an app or a message states about a model (degree, years, default epoch) comes
/// from here, never from a literal. The struct also describes a one-epoch model with a linear
/// SV such as WMM2025 (epoch 2025.0, degree 12, valid 2025.0-2030.0, no warning band) by data
/// alone: num_epochs = 1, first_epoch_year = 2025 (epoch_step_years is then unused),
/// valid_until_year = warn_after_year = 2030.0, default_epoch_year = 2025.0, max_degree = 12,
/// and rows 'g'/'h' n m with the two columns value [nT], SV [nT/yr].
struct igrf_coefficient_set {
  const char* name;                ///< e.g. "igrf14"
  const char* display_name;        ///< e.g. "IGRF-14", for messages and reports
  int max_degree;                  ///< highest degree n in the table
  int num_rows;                    ///< rows (g and h entries), in the order n = 1.., m = 0..n, g, h
  int num_epochs;                  ///< model epochs; each row has num_epochs values, then the SV
  int first_epoch_year;            ///< first epoch [year]: the earliest accepted decimal year
  int epoch_step_years;            ///< spacing of the epochs [years] (unused with one epoch)
  long double reference_radius_m;  ///< a [m]
  double valid_until_year;         ///< last accepted decimal year (extrapolation with the SV)
  double warn_after_year;          ///< decimal years after this get a warning flag
  double default_epoch_year;       ///< the epoch an app uses when none is given [year]
  const char* kind;                ///< 'g' or 'h', per row
  const unsigned char* degree;     ///< n, per row
  const unsigned char* order;      ///< m, per row
  const long double* values_nT;    ///< num_rows x (num_epochs + 1): values [nT], then SV [nT/yr]

  /// The last epoch [year], after which the SV applies.
  constexpr long double last_epoch_year() const noexcept {
    return static_cast<long double>(first_epoch_year) +
           static_cast<long double>(epoch_step_years) * static_cast<long double>(num_epochs - 1);
  }
  /// The first accepted decimal year [year].
  constexpr double first_year() const noexcept { return static_cast<double>(first_epoch_year); }
};

/// The same struct under a model-neutral name, for code that handles IGRF and WMM alike.
using sh_coefficient_set = igrf_coefficient_set;

/// IGRF-14 (IAGA V-MOD, doi:10.5281/zenodo.14012302): epochs 1900.0 ... 2025.0 every 5 years,
/// SV for 2025-2030 (degrees 1-8), degree 13 from 2000 (degrees 11-13 are zero before).
/// a = 6371.2 km. Valid 1900.0 to 2035.0, with a warning after 2030.0, as the official program
/// igrf14syn does (docs/igrf-notes.md, "Time").
inline constexpr igrf_coefficient_set igrf14 = {"igrf14",
                                                "IGRF-14",
                                                igrf_data::igrf14_max_degree,
                                                igrf_data::igrf14_num_rows,
                                                igrf_data::igrf14_num_epochs,
                                                igrf_data::igrf14_first_epoch_year,
                                                igrf_data::igrf14_epoch_step_years,
                                                6371200.0L,
                                                2035.0,
                                                2030.0,
                                                2025.0,
                                                igrf_data::igrf14_kind,
                                                igrf_data::igrf14_degree,
                                                igrf_data::igrf14_order,
                                                igrf_data::igrf14_values_nT};

/// The decimal years a set accepts, [first, last], and the year after which it warns.
struct igrf_year_range {
  double first_year;       ///< first accepted decimal year
  double last_year;        ///< last accepted decimal year
  double warn_after_year;  ///< later years are accepted with an extrapolation warning
};

/// The years `set` accepts (for messages: "must be in [first_year, last_year]").
constexpr igrf_year_range allowed_years(const igrf_coefficient_set& set) noexcept {
  return {set.first_year(), set.valid_until_year, set.warn_after_year};
}

/// The degrees a model of `set` may be truncated at: [1, set.max_degree].
struct igrf_degree_range {
  int min_degree;  ///< 1
  int max_degree;  ///< the set's maximum degree
};
constexpr igrf_degree_range allowed_degrees(const igrf_coefficient_set& set) noexcept {
  return {1, set.max_degree};
}

/// Why a model could not be built. The ranges themselves come from allowed_years() and
/// allowed_degrees() of the set, so that messages never hard-code one set's numbers.
enum class igrf_problem : unsigned char {
  none,
  not_built,               ///< a default-constructed model: nothing was asked for yet
  year_not_finite,         ///< the decimal year is NaN or infinite
  year_out_of_range,       ///< outside allowed_years(set)
  degree_out_of_range,     ///< outside allowed_degrees(set)
  set_degree_unsupported,  ///< the set's max_degree exceeds what the synthesis stores
  too_many_epochs,         ///< the set has more epochs than an igrf_series was sized for
  allocation_failed        ///< a run-time model (dipole/sh_model.hpp) could not get its storage
};

/// What is allowed, as a sentence fragment; the numbers are the set's (see allowed_years).
constexpr const char* to_string(igrf_problem p) noexcept {
  switch (p) {
    case igrf_problem::none: return "ok";
    case igrf_problem::not_built: return "no model was built (default-constructed)";
    case igrf_problem::year_not_finite: return "the decimal year must be finite";
    case igrf_problem::year_out_of_range:
      return "the decimal year must lie in the set's span (first epoch to valid_until)";
    case igrf_problem::degree_out_of_range: return "max_degree must be in [1, the set's degree]";
    case igrf_problem::set_degree_unsupported:
      return "the set's degree exceeds the synthesis' storage (degree 13 compiled in; "
             "sh_max_degree for a run-time model)";
    case igrf_problem::too_many_epochs:
      return "the set has more epochs than the series' Columns - 1";
    case igrf_problem::allocation_failed:
      return "the run-time model's coefficient storage could not be allocated";
  }
  return "unknown";
}

/// The outcome of building a model: a failure, or success with perhaps a warning.
struct igrf_status {
  igrf_problem problem = igrf_problem::none;
  /// The year lies after the set's warn_after_year: the SV is extrapolated beyond the span it
  /// was made for, and the model degrades (the official program warns too).
  bool extrapolation_warning = false;

  constexpr bool ok() const noexcept { return problem == igrf_problem::none; }
};

/// Checks a decimal year and a degree against a set, without building anything.
inline igrf_status check_igrf_request(long double decimal_year, int max_degree,
                                      const igrf_coefficient_set& set = igrf14) noexcept {
  igrf_status st;
  if (!std::isfinite(decimal_year)) {
    st.problem = igrf_problem::year_not_finite;
  } else if (!(decimal_year >= static_cast<long double>(set.first_epoch_year) &&
               decimal_year <= static_cast<long double>(set.valid_until_year))) {
    st.problem = igrf_problem::year_out_of_range;
  } else if (max_degree < 1 || max_degree > set.max_degree) {
    st.problem = igrf_problem::degree_out_of_range;
  } else {
    st.extrapolation_warning = decimal_year > static_cast<long double>(set.warn_after_year);
  }
  return st;
}

/// Where a decimal year falls in a set's time line (docs/igrf-notes.md, "Time"):
///   T_k <= t < T_k + step, T_k before the last epoch: g(t) = g_k + (t - T_k)/step (g_{k+1} - g_k)
///   t >= last epoch:                                   g(t) = g_last + SV (t - T_last)
/// The year must have passed check_igrf_request().
struct igrf_time_point {
  int column = 0;             ///< k: the epoch column at or before t
  bool use_sv = false;        ///< t at or after the last epoch
  long double weight = 0.0L;  ///< (t - T_k)/step, in [0, 1), or t - T_last [years] with SV

  igrf_time_point(const igrf_coefficient_set& set, long double decimal_year) noexcept {
    const long double first = static_cast<long double>(set.first_epoch_year);
    const long double step = static_cast<long double>(set.epoch_step_years);
    const long double last = set.last_epoch_year();
    // One epoch (WMM): every accepted year is at or after it, and step is never divided by.
    if (decimal_year >= last || set.num_epochs < 2) {
      column = set.num_epochs - 1;
      use_sv = true;
      weight = decimal_year - last;
      return;
    }
    int k = static_cast<int>(std::floor((decimal_year - first) / step));
    if (k < 0) k = 0;
    if (k > set.num_epochs - 2) k = set.num_epochs - 2;
    // The quotient may round up across an epoch; T_k itself decides.
    while (k > 0 && decimal_year < first + step * static_cast<long double>(k)) --k;
    column = k;
    weight = (decimal_year - (first + step * static_cast<long double>(k))) / step;
  }

  /// The coefficient of one row at this time [T], evaluated in W.
  template <class W>
  W value_T(const igrf_coefficient_set& set, int row) const noexcept;

  /// Its time derivative, the secular variation [T/yr], evaluated in W: the slope of the
  /// segment this time point lies on, (g_{k+1} - g_k)/step between epochs, the SV column at or
  /// after the last epoch. The rate is piecewise constant and right-continuous: at an epoch
  /// instant T_k it is the slope of the segment that starts there.
  template <class W>
  W rate_T_per_yr(const igrf_coefficient_set& set, int row) const noexcept;
};

/// One entry of a set's table in tesla, evaluated in W: the value at epoch `column` [T], or for
/// column == set.num_epochs the secular variation [T/yr]. This is the library's one nT -> T
/// conversion.
template <class W>
W igrf_table_T(const igrf_coefficient_set& set, int row, int column) noexcept {
  static_assert(std::is_floating_point_v<W>, "dipole: a floating-point type is needed");
  return static_cast<W>(set.values_nT[row * (set.num_epochs + 1) + column]) *
         static_cast<W>(constants::tesla_per_nanotesla);  // the table's one nT -> T step
}

template <class W>
W igrf_time_point::value_T(const igrf_coefficient_set& set, int row) const noexcept {
  const W w = static_cast<W>(weight);
  const W v0 = igrf_table_T<W>(set, row, column);
  if (use_sv) return v0 + igrf_table_T<W>(set, row, set.num_epochs) * w;
  return v0 + w * (igrf_table_T<W>(set, row, column + 1) - v0);
}

template <class W>
W igrf_time_point::rate_T_per_yr(const igrf_coefficient_set& set, int row) const noexcept {
  if (use_sv) return igrf_table_T<W>(set, row, set.num_epochs);
  return (igrf_table_T<W>(set, row, column + 1) - igrf_table_T<W>(set, row, column)) /
         static_cast<W>(set.epoch_step_years);
}

/// The Schmidt semi-normalised Gauss coefficient of one table row at a time point [T],
/// evaluated in S.
template <class S>
S igrf_gauss_coefficient_T(const igrf_coefficient_set& set, const igrf_time_point& when,
                           int row) noexcept {
  return when.value_T<S>(set, row);
}

}  // namespace dipole
