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
#include "dipole/sh_model.hpp"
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

  /// Whether a model read at run time takes the built-in models' path (an igrf_series: the
  /// batch, the SV and the gradient, bit for bit the built-in numbers for a built-in set's file):
  /// degree <= 13 and at most 26 epochs; otherwise the run-time model's path.
  static bool fits_series(const igrf_coefficient_set& set) noexcept {
    return set.max_degree <= dipole::detail::igrf_storage_degree &&
           set.num_epochs + 1 <= igrf14.num_epochs + 1;
  }

  /// A model read at run time (--model-file, dipole/io/sh_coefficient_file.hpp), truncated at
  /// max_degree. If fits_series(), the built-in path on the table's set; else a dipole::sh_model,
  /// rebuilt in place when the year changes (a fold of the table: about 1 ms at degree 133),
  /// point by point, with the field and the SV but no gradient (model_file_error refuses it).
  field_evaluator(std::shared_ptr<const sh_coefficient_table> table, int max_degree, bool geodetic)
      : series_(fits_series(table->set()) ? make_series(max_degree, table->set()) : nullptr),
        eval_(series_ ? dipole::ned_field_evaluator(*series_, kind_of(geodetic))
                      : dipole::ned_field_evaluator(kind_of(geodetic))),
        table_(series_ ? nullptr : table),
        table_degree_(max_degree),
        geodetic_(geodetic),
        series_table_(series_ ? std::move(table) : nullptr) {}

  void want_derivatives(bool sv, bool gradient) noexcept { eval_.want_derivatives(sv, gradient); }
  bool prepare(double year) noexcept {
    if (!table_) return eval_.prepare(year);
    if (table_model_.ok() && table_model_.decimal_year() == year) return true;
    return table_model_.rebuild(year, table_degree_, table_->set()).ok();
  }
  bool accepts(double year) const noexcept {
    if (!table_) return eval_.accepts(year);
    return check_igrf_request(static_cast<long double>(year), table_degree_, table_->set()).ok();
  }

  /// ned_field_evaluator::field_NED_years on points in km and degrees.
  void field_NED_years(std::size_t count, const double* year, const double* second_km,
                       const double* colat_deg, const double* lon_deg, double* B_NED_T) noexcept {
    if (table_) {
      for (std::size_t k = 0; k < count; ++k) {
        Vector3<double> B = Vector3<double>::Constant(std::nan(""));
        if (prepare(year[k])) {
          const table_point p = table_point_of(second_km[k], colat_deg[k], lon_deg[k]);
          B = p.C * table_model_.field_E(p.r_E);
        }
        for (int i = 0; i < 3; ++i) B_NED_T[3 * k + std::size_t(i)] = B[i];
      }
      return;
    }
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
    if (table_) {
      const table_point p = table_point_of(second_km, colat_deg, lon_deg);
      ned_derivatives d;
      d.sv_T_per_yr = p.C * table_model_.field_and_rate_E(p.r_E).dB_dt_E;
      d.G_T_m = Matrix3<double>::Constant(std::nan(""));
      return d;
    }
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

  /// A point's Earth-fixed position and NED frame, as ned_field_evaluator makes them (geocentric
  /// on the sphere, geodetic from the WGS84 ellipsoid with latitude = 90 deg - colatitude).
  struct table_point {
    Vector3<double> r_E;
    Matrix3<double> C;
  };
  table_point table_point_of(double second_km, double colat_deg, double lon_deg) const noexcept {
    double r_m = 0, colat = 0, lon = 0;
    to_si(second_km, colat_deg, lon_deg, r_m, colat, lon);
    const double st = std::sin(colat), ct = std::cos(colat);
    const double sp = std::sin(lon), cp = std::cos(lon);
    table_point p;
    p.r_E = geodetic_ ? geocentric_from_geodetic_trig<double>(ct, st, sp, cp, r_m).r_E
                      : position_E_from_spherical_trig<double>(r_m, st, ct, sp, cp);
    p.C = dcm_NED_E_from_trig<double>(st, ct, sp, cp);
    return p;
  }

  std::shared_ptr<const igrf_series<double>> series_;
  dipole::ned_field_evaluator eval_;
  // --model-file: the table and its model at the last year (empty for the built-in models).
  std::shared_ptr<const sh_coefficient_table> table_;
  int table_degree_ = 0;
  bool geodetic_ = false;
  sh_model<double> table_model_;
  std::shared_ptr<const sh_coefficient_table> series_table_;  // the set series_ points into
};

}  // namespace dipole::io
