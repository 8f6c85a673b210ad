#pragma once
// The field at Earth-fixed points, each at its own decimal year, in the point's local
// north/east/down frame: geocentric (a radius and the geocentric colatitude) or geodetic (a
// height above the WGS84 ellipsoid and the geodetic colatitude, dipole/geodetic.hpp). The model
// is a spherical-harmonic series (IGRF-14 or WMM2025 through dipole/igrf_series.hpp: the year
// may change on every point) or IGRF-14's epoch dipole (dipole/epoch_dipole.hpp); with it the
// secular variation and the gradient tensor in the same NED basis (dipole/ned.hpp).
//
// This is what dipole-field and dipole.field compute: both reach it through the io layer's
// dipole/io/field_evaluator.hpp, which converts their degrees and kilometres at the edge, so
// both give the same doubles. Per point: noexcept and no allocation (the series is the caller's,
// shared and read-only). An evaluator is about 76 KB (the 47 KB derivative model and a 28 KB
// chunk of positions): put it on the heap on a small stack.

#include <array>
#include <cmath>
#include <cstddef>

#include "dipole/epoch_dipole.hpp"
#include "dipole/geodetic.hpp"
#include "dipole/igrf_batch.hpp"
#include "dipole/igrf_derivatives.hpp"
#include "dipole/igrf_series.hpp"
#include "dipole/ned.hpp"
#include "dipole/vector_dipole.hpp"

namespace dipole {

/// The field's derivatives at one point, in the point's NED basis.
struct ned_derivatives {
  Vector3<double> sv_T_per_yr;  ///< the secular variation dB_NED/dt at the fixed point [T/yr]
  Matrix3<double> G_T_m;        ///< (G)_ik = dB_i/ds_k, s the displacement along N, E, D [T/m]
};

/// Where a point is: geocentric (r_or_h_m a radius, colat_rad the geocentric colatitude) or
/// geodetic (r_or_h_m the WGS84 height, colat_rad the geodetic colatitude); lon_rad east.
enum class ned_kind : unsigned char { geocentric, geodetic };

class ned_field_evaluator {
 public:
  /// The points' field from `series` (which must outlive the evaluator).
  ned_field_evaluator(const igrf_series<double>& series, ned_kind kind) noexcept
      : series_(&series), geodetic_(kind == ned_kind::geodetic) {}
  /// The points' field from IGRF-14's epoch dipole of each point's year.
  explicit ned_field_evaluator(ned_kind kind) noexcept
      : series_(nullptr), geodetic_(kind == ned_kind::geodetic) {}

  /// What prepare() builds for derivatives(): the series' SV and gradient weights (a field-only
  /// model without them); the dipole's rate is a closed form.
  void want_derivatives(bool sv, bool gradient) noexcept {
    want_sv_ = sv;
    want_gradient_ = gradient;
    has_model_ = false;
  }

  /// Builds (or reuses) the model for `year`; false if the model refuses the year.
  bool prepare(double year) noexcept {
    if (has_model_ && year == year_) return true;
    if (series_) {
      // The year may change on every point: interpolate the pre-folded epochs (igrf_series).
      if (!series_->model_at(year, igrf_, {want_sv_, want_gradient_}).ok()) return false;
    } else {
      const auto built = make_epoch_dipole<double>(year);
      if (!built.ok()) return false;
      dipole_ = built.value.vector();  // the library's one vector dipole
      // The epoch dipole is IGRF's degree-1 truncation: its SV is that model's, the field of
      // the degree-1 rates' dipole.
      dipole_rate_ = built.value.vector_rate_per_yr();
    }
    year_ = year;
    has_model_ = true;
    return true;
  }

  /// Whether the model takes `year`.
  bool accepts(double year) const noexcept {
    if (series_) return series_->status_at(year).ok();
    return make_epoch_dipole<double>(year).ok();
  }

  /// The field [T] in each point's NED frame, each point at its own year[k], into
  /// B_NED_T[3 k + i]. The series many points at a time (igrf_series_field_E_batch: bit for bit
  /// its field_E); the dipole point by point (prepare, then its closed form). A year the model
  /// refuses gives NaN (check accepts() first).
  void field_NED_years(std::size_t count, const double* year, const double* r_or_h_m,
                       const double* colat_rad, const double* lon_rad, double* B_NED_T) noexcept {
    if (!series_) {
      for (std::size_t k = 0; k < count; ++k) {
        Vector3<double> B = Vector3<double>::Constant(std::nan(""));
        if (prepare(year[k])) B = dipole_field_NED(r_or_h_m[k], colat_rad[k], lon_rad[k]);
        for (int i = 0; i < 3; ++i) B_NED_T[3 * k + std::size_t(i)] = B[i];
      }
      return;
    }
    double* x = chunk_.data();
    double *y = x + chunk, *z = y + chunk, *st = z + chunk, *ct = st + chunk, *sp = ct + chunk,
           *cp = sp + chunk;
    for (std::size_t from = 0; from < count; from += chunk) {
      const std::size_t n = count - from < chunk ? count - from : chunk;
      for (std::size_t j = 0; j < n; ++j) {
        const std::size_t k = from + j;
        const Vector3<double> r_E =
            position_E(r_or_h_m[k], colat_rad[k], lon_rad[k], st[j], ct[j], sp[j], cp[j]);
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

  /// The secular variation and the gradient at a point of the prepare()d year, in its NED basis
  /// C: sv = C dB_E/dt, G = C G_E C^T (gradient_NED, dipole/ned.hpp). The dipole's gradient is
  /// its closed form (vector_dipole::gradient_E), its SV that of IGRF's degree 1
  /// (epoch_dipole::vector_rate_per_yr). Only the parts asked for by want_derivatives() are
  /// computed (the others are NaN).
  ned_derivatives derivatives(double r_or_h_m, double colat_rad, double lon_rad) const noexcept {
    const double st = std::sin(colat_rad), ct = std::cos(colat_rad);
    const double sp = std::sin(lon_rad), cp = std::cos(lon_rad);
    const Matrix3<double> C = dcm_NED_E_from_trig<double>(st, ct, sp, cp);
    const Vector3<double> r_E = position_E_from_trig(r_or_h_m, st, ct, sp, cp);
    ned_derivatives d;
    d.sv_T_per_yr = Vector3<double>::Constant(std::nan(""));
    d.G_T_m = Matrix3<double>::Constant(std::nan(""));
    if (want_sv_)
      d.sv_T_per_yr =
          C * (series_ ? igrf_.secular_variation_E_T_per_yr(r_E) : dipole_rate_.field_E(r_E));
    if (want_gradient_) {
      const Matrix3<double> G_E =
          series_ ? igrf_.field_and_gradient_E(r_E).G_E : dipole_.gradient_E(r_E);
      d.G_T_m = gradient_NED<double>(G_E, C);
    }
    return d;
  }

 private:
  /// Points per call of the series batch: enough for uniform years to fill the kernel's lanes
  /// segment by segment.
  static constexpr std::size_t chunk = 512;

  /// The prepare()d dipole's B [T] in the point's NED frame.
  Vector3<double> dipole_field_NED(double r_or_h_m, double colat, double lon) const noexcept {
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

  /// The Earth-fixed position [m] of a point from the sines and cosines of its colatitude and
  /// longitude: on the sphere (geocentric, as igrf_model::field_trig makes it) or from the WGS84
  /// ellipsoid (geodetic, as field_geodetic_trig makes it).
  Vector3<double> position_E_from_trig(double r_or_h_m, double st, double ct, double sp,
                                       double cp) const noexcept {
    if (geodetic_) return geocentric_from_geodetic_trig<double>(ct, st, sp, cp, r_or_h_m).r_E;
    return position_E_from_spherical_trig<double>(r_or_h_m, st, ct, sp, cp);
  }

  /// The same, with the sines and cosines it makes, of which the NED frame is made.
  Vector3<double> position_E(double r_or_h_m, double colat, double lon, double& st, double& ct,
                             double& sp, double& cp) const noexcept {
    st = std::sin(colat), ct = std::cos(colat);
    sp = std::sin(lon), cp = std::cos(lon);
    return position_E_from_trig(r_or_h_m, st, ct, sp, cp);
  }

  const igrf_series<double>* series_;
  bool geodetic_;
  bool has_model_ = false;
  double year_ = 0;
  bool want_sv_ = false, want_gradient_ = false;
  // The field model with the derivatives asked for (47 KB; reused from year to year).
  igrf_derivative_model<double> igrf_;
  // field_NED_years' chunk: positions (then the field), the colatitudes' and longitudes' trig.
  std::array<double, 7 * chunk> chunk_{};
  vector_dipole<double> dipole_{0.0, Vector3<double>::Zero()};
  vector_dipole<double> dipole_rate_{0.0, Vector3<double>::Zero()};  // its field: the SV [T/yr]
};

}  // namespace dipole
