#pragma once
// dipole-field's models by name, and its evaluator: the library's field at points in the local
// north/east/down frame (dipole/ned_field.hpp), given in dipole-field's units (km, degrees). In
// a header so that the app and the Python module (python/src/module.cpp) run the same code.

#include <cmath>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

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
  /// rebuilt in place when the year changes (a fold of the table: a few ms at degree 133), with
  /// the field, the SV and the gradient. field_NED_years runs it many points at a time: the
  /// points of one year that share a circle of latitude (the same radius or height and
  /// colatitude on consecutive lines, a grid's row) through sh_model::field_circle_E, the others
  /// through its lane kernel (field_E_batch: bit for bit field_E).
  field_evaluator(std::shared_ptr<const sh_coefficient_table> table, int max_degree, bool geodetic)
      : series_(fits_series(table->set()) ? make_series(max_degree, table->set()) : nullptr),
        eval_(series_ ? dipole::ned_field_evaluator(*series_, kind_of(geodetic))
                      : dipole::ned_field_evaluator(kind_of(geodetic))),
        table_(series_ ? nullptr : table),
        table_degree_(max_degree),
        geodetic_(geodetic),
        series_table_(series_ ? std::move(table) : nullptr) {}

  void want_derivatives(bool sv, bool gradient) noexcept {
    eval_.want_derivatives(sv, gradient);
    want_sv_ = sv;
    want_gradient_ = gradient;
  }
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
                       const double* colat_deg, const double* lon_deg, double* B_NED_T) {
    if (table_) return table_field_NED_years(count, year, second_km, colat_deg, lon_deg, B_NED_T);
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

  /// The derivatives of point `index` of the last field_NED_years call (the point at second_km,
  /// colat_deg, lon_deg, after prepare(its year)): for a model file, the SV that call made
  /// beside the field (with want_derivatives(true, ...)) and the gradient here; otherwise
  /// derivatives().
  ned_derivatives block_derivatives(std::size_t index, double second_km, double colat_deg,
                                    double lon_deg) const noexcept {
    if (!table_ || !want_sv_ || 3 * index + 2 >= block_sv_.size())
      return derivatives(second_km, colat_deg, lon_deg);
    ned_derivatives d;
    d.sv_T_per_yr =
        Vector3<double>(block_sv_[3 * index], block_sv_[3 * index + 1], block_sv_[3 * index + 2]);
    d.G_T_m = table_gradient(second_km, colat_deg, lon_deg);
    return d;
  }

  /// ned_field_evaluator::derivatives at a point in km and degrees.
  ned_derivatives derivatives(double second_km, double colat_deg, double lon_deg) const noexcept {
    if (table_) {
      const table_point p = table_point_of(second_km, colat_deg, lon_deg);
      ned_derivatives d;
      d.sv_T_per_yr = p.C * table_model_.field_and_rate_E(p.r_E).dB_dt_E;
      d.G_T_m = table_gradient(second_km, colat_deg, lon_deg);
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

  /// The gradient G = C G_E C^T [T/m] of the run-time model at a point (NaN if not prepared, or
  /// not wanted: want_derivatives(..., false)).
  Matrix3<double> table_gradient(double second_km, double colat_deg,
                                 double lon_deg) const noexcept {
    if (!want_gradient_) return Matrix3<double>::Constant(std::nan(""));
    const table_point p = table_point_of(second_km, colat_deg, lon_deg);
    return gradient_NED<double>(table_model_.field_and_gradient_E(p.r_E).G_E, p.C);
  }

  /// field_NED_years for a model file: runs of one year, in them runs of one circle of latitude
  /// (at least circle_min points: below, the circle's O(N^2) set-up costs more than it saves)
  /// through the circle synthesis, the rest gathered for the lane kernel; the SV beside the
  /// field when wanted (block_sv_, for block_derivatives).
  void table_field_NED_years(std::size_t count, const double* year, const double* second_km,
                             const double* colat_deg, const double* lon_deg, double* B_NED_T) {
    constexpr std::size_t circle_min = 16;
    const double nan = std::nan("");
    block_sv_.assign(want_sv_ ? 3 * count : 0, nan);
    for (std::size_t i = 0; i < 3 * count; ++i) B_NED_T[i] = nan;
    for (std::vector<double>* v : {&bx_, &by_, &bz_, &sx_, &sy_, &sz_, &px_, &py_, &pz_, &c_, &s_})
      v->resize(count);
    index_.resize(count);
    gathered_.resize(count);
    // The outputs of points[j] (E components, j < n) turned to NED at point index_[j].
    const auto put = [&](std::size_t n) {
      for (std::size_t j = 0; j < n; ++j) {
        const std::size_t k = index_[j];
        const table_point p = table_point_of(second_km[k], colat_deg[k], lon_deg[k]);
        const Vector3<double> B = p.C * Vector3<double>(bx_[j], by_[j], bz_[j]);
        for (int i = 0; i < 3; ++i) B_NED_T[3 * k + std::size_t(i)] = B[i];
        if (want_sv_) {
          const Vector3<double> sv = p.C * Vector3<double>(sx_[j], sy_[j], sz_[j]);
          for (int i = 0; i < 3; ++i) block_sv_[3 * k + std::size_t(i)] = sv[i];
        }
      }
    };
    std::size_t k = 0;
    while (k < count) {
      std::size_t end = k + 1;
      while (end < count && year[end] == year[k]) ++end;
      if (prepare(year[k])) {
        std::size_t scattered = 0;  // gathered in px_, py_, pz_, their indices in gathered_
        std::size_t i = k;
        while (i < end) {
          std::size_t j = i + 1;
          while (j < end && second_km[j] == second_km[i] && colat_deg[j] == colat_deg[i]) ++j;
          if (j - i >= circle_min) {
            // The circle through the row: (rho, 0, z) at longitude 0, each point's cos, sin.
            const Vector3<double> r0 = table_point_of(second_km[i], colat_deg[i], 0.0).r_E;
            for (std::size_t q = i; q < j; ++q) {
              const double lon = deg_to_rad<double>(static_cast<long double>(lon_deg[q]));
              c_[q - i] = std::cos(lon);
              s_[q - i] = std::sin(lon);
              index_[q - i] = q;
            }
            const std::size_t n = j - i;
            if (want_sv_)
              table_model_.field_and_rate_circle_E(r0[0], r0[2], n, c_.data(), s_.data(),
                                                   bx_.data(), by_.data(), bz_.data(), sx_.data(),
                                                   sy_.data(), sz_.data());
            else
              table_model_.field_circle_E(r0[0], r0[2], n, c_.data(), s_.data(), bx_.data(),
                                          by_.data(), bz_.data());
            put(n);
          } else {
            for (std::size_t q = i; q < j; ++q) {
              const Vector3<double> r = table_point_of(second_km[q], colat_deg[q], lon_deg[q]).r_E;
              px_[scattered] = r[0], py_[scattered] = r[1], pz_[scattered] = r[2];
              gathered_[scattered++] = q;
            }
          }
          i = j;
        }
        if (scattered > 0) {
          if (want_sv_)
            table_model_.field_and_rate_E_batch(scattered, px_.data(), py_.data(), pz_.data(),
                                                bx_.data(), by_.data(), bz_.data(), sx_.data(),
                                                sy_.data(), sz_.data());
          else
            table_model_.field_E_batch(scattered, px_.data(), py_.data(), pz_.data(), bx_.data(),
                                       by_.data(), bz_.data());
          for (std::size_t q = 0; q < scattered; ++q) index_[q] = gathered_[q];
          put(scattered);
        }
      }
      k = end;
    }
  }

  std::shared_ptr<const igrf_series<double>> series_;
  dipole::ned_field_evaluator eval_;
  // --model-file: the table and its model at the last year (empty for the built-in models).
  std::shared_ptr<const sh_coefficient_table> table_;
  int table_degree_ = 0;
  bool geodetic_ = false;
  sh_model<double> table_model_;
  std::shared_ptr<const sh_coefficient_table> series_table_;  // the set series_ points into
  bool want_sv_ = false, want_gradient_ = true;
  // table_field_NED_years' scratch (E components out, points in, cos/sin, the points' indices)
  // and the block's SV in NED [T/yr].
  std::vector<double> bx_, by_, bz_, sx_, sy_, sz_, px_, py_, pz_, c_, s_, block_sv_;
  std::vector<std::size_t> index_, gathered_;
};

}  // namespace dipole::io
