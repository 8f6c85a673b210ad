#pragma once
// What dipole-field computes at one point: IGRF-14 or WMM2025 (per-point years through
// igrf_series) or IGRF-14's epoch dipole, geocentric or geodetic, in the local north/east/down frame. In a header so
// that the app and the Python module (python/src/module.cpp) run the same code.

#include <cmath>
#include <cstddef>
#include <memory>
#include <vector>

#include "dipole/epoch_dipole.hpp"
#include "dipole/geodetic.hpp"
#include "dipole/igrf.hpp"
#include "dipole/igrf_batch.hpp"
#include "dipole/ned.hpp"
#include "dipole/params.hpp"
#include "dipole/vector_dipole.hpp"
#include "dipole/wmm2025.hpp"

namespace dipole::io {

enum class model_kind { igrf, dipole, wmm };

/// The model a --model word names (dipole-field's choices: igrf, dipole, wmm).
inline model_kind model_kind_of(const std::string& word) {
  if (word == "dipole") return model_kind::dipole;
  if (word == "wmm") return model_kind::wmm;
  return model_kind::igrf;
}

/// The coefficient set a model synthesises (the dipole is IGRF-14's degree 1).
inline const igrf_coefficient_set& set_of(model_kind model) noexcept {
  return model == model_kind::wmm ? wmm2025 : igrf14;
}

/// Whether the model is a spherical-harmonic series (and so needs a series).
inline bool uses_series(model_kind model) noexcept { return model != model_kind::dipole; }

/// The field at one point with its derivatives, all in the output's NED basis (geocentric, or
/// geodetic with --geodetic).
struct ned_derivatives {
  Vector3<double> sv_T_per_yr;  ///< the secular variation dB_NED/dt at the fixed point [T/yr]
  Matrix3<double> G_T_m;        ///< (G)_ik = dB_i/ds_k, s the displacement along N, E, D [T/m]
};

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
      : model_(model), geodetic_(geodetic), series_(std::move(series)) {}

  /// Asks prepare() for what derivatives() needs: the IGRF model's SV and gradient weights (a
  /// field-only model without them), the dipole's rate (closed forms, no SH model).
  void want_derivatives(bool sv, bool gradient) {
    want_sv_ = sv;
    want_gradient_ = gradient;
    has_model_ = false;
  }

  /// Builds (or reuses) the model for `year`; false if the library refuses it.
  bool prepare(double year) {
    if (has_model_ && year == year_) return true;
    if (uses_series(model_)) {
      // The year may change on every line: interpolate the pre-folded epochs (igrf_series).
      if (!series_->model_at(year, igrf_, {want_sv_, want_gradient_}).ok()) return false;
    } else {
      const auto built = make_epoch_dipole<double>(year);
      if (!built.ok()) return false;
      dipole_ = built.dipole.vector();  // the library's one vector dipole
      // The epoch dipole is IGRF's degree-1 truncation: its SV is that model's, the field of
      // the degree-1 rates' dipole.
      dipole_rate_ = built.dipole.vector_rate_per_yr();
    }
    year_ = year;
    has_model_ = true;
    return true;
  }

  /// Whether the model takes `year` (the guard before field_NED_years: the callers check the
  /// range first).
  bool accepts(double year) const {
    if (uses_series(model_)) return series_->status_at(year).ok();
    return make_epoch_dipole<double>(year).ok();
  }

  /// The field [T] in the output NED frame at `count` points, each at its own year[k], into
  /// B_NED_T[3 k + i]: IGRF and WMM from the series at each point's year, many points at a
  /// time (igrf_series_field_E_batch: bit for bit its field_E), on the positions position_E
  /// makes; the dipole point by point (prepare, then its closed form). dipole-field and the Python
  /// module both call it, so their values are the same doubles. A year the model refuses gives
  /// NaN (check accepts() first).
  void field_NED_years(std::size_t count, const double* year, const double* second_km,
                       const double* colat_deg, const double* lon_deg, double* B_NED_T) {
    if (!uses_series(model_)) {
      for (std::size_t k = 0; k < count; ++k) {
        Vector3<double> B = Vector3<double>::Constant(std::nan(""));
        if (prepare(year[k])) B = dipole_field_NED(second_km[k], colat_deg[k], lon_deg[k]);
        for (int i = 0; i < 3; ++i) B_NED_T[3 * k + std::size_t(i)] = B[i];
      }
      return;
    }
    // 512 points: enough for uniform years to fill the kernel's lanes segment by segment.
    constexpr std::size_t chunk = 512;
    positions_.resize(7 * chunk);
    double* x = positions_.data();
    double *y = x + chunk, *z = y + chunk, *st = z + chunk, *ct = st + chunk, *sp = ct + chunk,
           *cp = sp + chunk;
    for (std::size_t from = 0; from < count; from += chunk) {
      const std::size_t n = count - from < chunk ? count - from : chunk;
      for (std::size_t j = 0; j < n; ++j) {
        const std::size_t k = from + j;
        const Vector3<double> r_E =
            position_E(second_km[k], colat_deg[k], lon_deg[k], st[j], ct[j], sp[j], cp[j]);
        x[j] = r_E[0], y[j] = r_E[1], z[j] = r_E[2];
      }
      // In place: the field overwrites the positions.
      igrf_series_field_E_batch<chunk>(*series_, n, year + from, x, y, z, x, y, z);
      for (std::size_t j = 0; j < n; ++j) {
        const Vector3<double> B = dcm_NED_E_from_trig<double>(st[j], ct[j], sp[j], cp[j]) *
                                  Vector3<double>(x[j], y[j], z[j]);
        for (int i = 0; i < 3; ++i) B_NED_T[3 * (from + j) + std::size_t(i)] = B[i];
      }
    }
  }

  /// The secular variation and the gradient at the point of field_NED_years, in its NED basis C:
  /// sv = C dB_E/dt, G = C G_E C^T (gradient_NED of dipole/ned.hpp). The dipole's gradient is
  /// its closed form (vector_dipole::gradient_E), its SV that of IGRF's degree 1
  /// (epoch_dipole::vector_rate_per_yr). Only the parts
  /// asked for by want_derivatives() are computed (the others are NaN).
  ned_derivatives derivatives(double second_km, double colat_deg, double lon_deg) const {
    const double colat = deg_to_rad<double>(static_cast<long double>(colat_deg));
    const double lon = deg_to_rad<double>(static_cast<long double>(lon_deg));
    const double r_or_h_m = second_km * 1000.0;
    const double st = std::sin(colat), ct = std::cos(colat);
    const double sp = std::sin(lon), cp = std::cos(lon);
    // Geocentric: C at the colatitude, r_E on the sphere; geodetic: C at the geodetic
    // colatitude, r_E from the ellipsoid (as position_E).
    const Matrix3<double> C = dcm_NED_E_from_trig<double>(st, ct, sp, cp);
    const Vector3<double> r_E =
        geodetic_ ? geocentric_from_geodetic_trig<double>(ct, st, sp, cp, r_or_h_m).r_E
                  : Vector3<double>(r_or_h_m * st * cp, r_or_h_m * st * sp, r_or_h_m * ct);
    ned_derivatives d;
    d.sv_T_per_yr = Vector3<double>::Constant(std::nan(""));
    d.G_T_m = Matrix3<double>::Constant(std::nan(""));
    const bool igrf = uses_series(model_);  // igrf or wmm
    if (want_sv_)
      d.sv_T_per_yr =
          C * (igrf ? igrf_.secular_variation_E_T_per_yr(r_E) : dipole_rate_.field_E(r_E));
    if (want_gradient_) {
      const Matrix3<double> G_E =
          igrf ? igrf_.field_and_gradient_E(r_E).G_E : dipole_.gradient_E(r_E);
      d.G_T_m = gradient_NED<double>(G_E, C);
    }
    return d;
  }

 private:
  /// The prepare()d dipole's B [T] in the output NED frame (geocentric, or geodetic with
  /// --geodetic).
  Vector3<double> dipole_field_NED(double second_km, double colat_deg, double lon_deg) const {
    const double colat = deg_to_rad<double>(static_cast<long double>(colat_deg));
    const double lon = deg_to_rad<double>(static_cast<long double>(lon_deg));
    const double r_or_h_m = second_km * 1000.0;
    if (!geodetic_)
      return dcm_NED_E<double>(colat, lon) *
             dipole_.field_E(position_E_from_spherical<double>(r_or_h_m, colat, lon));
    // Geodetic latitude = 90 deg - colatitude: sin(lat) = cos(colat), cos(lat) = sin(colat),
    // taken from the colatitude itself so that 90 - colat is never rounded.
    const double st = std::sin(colat), ct = std::cos(colat);
    const double sp = std::sin(lon), cp = std::cos(lon);
    const geocentric_point<double> g =
        geocentric_from_geodetic_trig<double>(ct, st, sp, cp, r_or_h_m);
    // The geodetic NED frame is dcm_NED_E at the geodetic colatitude (dipole/geodetic.hpp).
    return dcm_NED_E_from_trig<double>(st, ct, sp, cp) * dipole_.field_E(g.r_E);
  }

  /// The Earth-fixed position [m] of the point: on the sphere (geocentric: r at the
  /// colatitude, as igrf_model::field_trig makes it) or from the WGS84 ellipsoid (--geodetic,
  /// the geodetic colatitude and height, as field_geodetic_trig makes it), with the sines and
  /// cosines of its colatitude and longitude, which the NED frame is made of.
  Vector3<double> position_E(double second_km, double colat_deg, double lon_deg, double& st,
                             double& ct, double& sp, double& cp) const {
    const double colat = deg_to_rad<double>(static_cast<long double>(colat_deg));
    const double lon = deg_to_rad<double>(static_cast<long double>(lon_deg));
    const double r_or_h_m = second_km * 1000.0;
    st = std::sin(colat), ct = std::cos(colat);
    sp = std::sin(lon), cp = std::cos(lon);
    if (geodetic_) return geocentric_from_geodetic_trig<double>(ct, st, sp, cp, r_or_h_m).r_E;
    return Vector3<double>(r_or_h_m * st * cp, r_or_h_m * st * sp, r_or_h_m * ct);
  }

  model_kind model_;
  bool geodetic_;
  std::shared_ptr<const igrf_series<double>> series_;
  bool has_model_ = false;
  double year_ = 0;
  bool want_sv_ = false, want_gradient_ = false;
  // The field model with the derivatives asked for (47 KB; one per evaluator, reused per year).
  igrf_derivative_model<double> igrf_;
  std::vector<double> positions_;  // field_NED_years' chunk: positions, then sines and cosines
  vector_dipole<double> dipole_{0.0, Vector3<double>::Zero()};
  vector_dipole<double> dipole_rate_{0.0, Vector3<double>::Zero()};  // its field: the SV [T/yr]
};

}  // namespace dipole::io
