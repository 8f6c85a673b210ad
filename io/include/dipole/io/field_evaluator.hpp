#pragma once
// dipole-field's models by name, and its evaluator: the library's field at points in the local
// north/east/down frame (dipole/ned_field.hpp), given in dipole-field's units (km, degrees). In
// a header so that the app and the Python module (python/src/module.cpp) run the same code.

#include <cstddef>
#include <memory>
#include <string>

#include "dipole/igrf.hpp"
#include "dipole/io/model_sets.hpp"
#include "dipole/io/named.hpp"
#include "dipole/ned_field.hpp"
#include "dipole/params.hpp"
#include "dipole/wmm2025.hpp"

namespace dipole::io {

using dipole::ned_derivatives;

/// dipole::ned_field_evaluator for points in dipole-field's units (radius or height in km,
/// colatitude and longitude in degrees), converted here, at the edge; it owns (a share of) the
/// series it evaluates.
class field_evaluator {
 public:
  /// The pre-folded epochs of `set` (IGRF-14 by default) truncated at max_degree (250 KB: on
  /// the heap); build it once and share it between evaluators: it is read-only after
  /// construction.
  static std::shared_ptr<const igrf_series<double>> make_series(
      int max_degree, const igrf_coefficient_set& set = igrf14) {
    return std::make_shared<const igrf_series<double>>(max_degree, set);
  }

  field_evaluator(model_kind model, int max_degree, bool geodetic)
      : field_evaluator(model,
                        uses_series(model) ? make_series(max_degree, set_of(model)) : nullptr,
                        geodetic) {}

  /// With a series from make_series of the model's set (required for igrf and wmm).
  field_evaluator(model_kind model, std::shared_ptr<const igrf_series<double>> series,
                  bool geodetic)
      : series_(uses_series(model) ? std::move(series) : nullptr),
        eval_(series_ ? dipole::ned_field_evaluator(*series_, kind_of(geodetic))
                      : dipole::ned_field_evaluator(kind_of(geodetic))) {}

  void want_derivatives(bool sv, bool gradient) noexcept { eval_.want_derivatives(sv, gradient); }
  bool prepare(double year) noexcept { return eval_.prepare(year); }
  bool accepts(double year) const noexcept { return eval_.accepts(year); }

  /// ned_field_evaluator::field_NED_years on points in km and degrees.
  void field_NED_years(std::size_t count, const double* year, const double* second_km,
                       const double* colat_deg, const double* lon_deg, double* B_NED_T) noexcept {
    constexpr std::size_t chunk = 512;
    double r_m[chunk]{}, colat_rad[chunk]{}, lon_rad[chunk]{};  // zeros: no lane reads garbage
    for (std::size_t from = 0; from < count; from += chunk) {
      const std::size_t n = count - from < chunk ? count - from : chunk;
      for (std::size_t j = 0; j < n; ++j)
        to_si(second_km[from + j], colat_deg[from + j], lon_deg[from + j], r_m[j], colat_rad[j],
              lon_rad[j]);
      eval_.field_NED_years(n, year + from, r_m, colat_rad, lon_rad, B_NED_T + 3 * from);
    }
  }

  /// ned_field_evaluator::derivatives at a point in km and degrees.
  ned_derivatives derivatives(double second_km, double colat_deg, double lon_deg) const noexcept {
    double r_m = 0, colat_rad = 0, lon_rad = 0;
    to_si(second_km, colat_deg, lon_deg, r_m, colat_rad, lon_rad);
    return eval_.derivatives(r_m, colat_rad, lon_rad);
  }

 private:
  static dipole::ned_kind kind_of(bool geodetic) noexcept {
    return geodetic ? dipole::ned_kind::geodetic : dipole::ned_kind::geocentric;
  }
  /// km and degrees to metres and radians (through long double: the degree's rounding once).
  static void to_si(double second_km, double colat_deg, double lon_deg, double& r_m,
                    double& colat_rad, double& lon_rad) noexcept {
    r_m = second_km * 1000.0;
    colat_rad = deg_to_rad<double>(static_cast<long double>(colat_deg));
    lon_rad = deg_to_rad<double>(static_cast<long double>(lon_deg));
  }

  std::shared_ptr<const igrf_series<double>> series_;
  dipole::ned_field_evaluator eval_;
};

}  // namespace dipole::io
