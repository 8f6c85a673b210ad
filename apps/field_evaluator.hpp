#pragma once
// What dipole-field computes at one point: IGRF-14 (per-point years through igrf_series) or
// its epoch dipole, geocentric or geodetic, in the local north/east/down frame. In a header so
// that the app and the Python module (python/src/module.cpp) run the same code.

#include <cmath>
#include <memory>

#include "dipole/epoch_dipole.hpp"
#include "dipole/geodetic.hpp"
#include "dipole/igrf.hpp"
#include "dipole/ned.hpp"
#include "dipole/params.hpp"
#include "dipole/vector_dipole.hpp"

namespace dipole::app {

enum class model_kind { igrf, dipole };

/// The field at one point with its derivatives, all in the output's NED basis (geocentric, or
/// geodetic with --geodetic).
struct ned_derivatives {
  Vector3<double> sv_T_per_yr;  ///< the secular variation dB_NED/dt at the fixed point [T/yr]
  Matrix3<double> G_T_m;        ///< (G)_ik = dB_i/ds_k, s the displacement along N, E, D [T/m]
};

class field_evaluator {
 public:
  /// The pre-folded epochs of IGRF-14 truncated at max_degree (250 KB: on the heap); build it
  /// once and share it between evaluators: it is read-only after construction.
  static std::shared_ptr<const igrf_series<double>> make_series(int max_degree) {
    return std::make_shared<const igrf_series<double>>(max_degree);
  }

  field_evaluator(model_kind model, int max_degree, bool geodetic)
      : field_evaluator(model, model == model_kind::igrf ? make_series(max_degree) : nullptr,
                        geodetic) {}

  /// With a series from make_series (required for model_kind::igrf).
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
    if (model_ == model_kind::igrf) {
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

  /// B [T] in the output NED frame (geocentric, or geodetic with --geodetic), through the
  /// library's own entry points.
  Vector3<double> field_NED(double second_km, double colat_deg, double lon_deg) const {
    const double colat = deg_to_rad<double>(static_cast<long double>(colat_deg));
    const double lon = deg_to_rad<double>(static_cast<long double>(lon_deg));
    const double r_or_h_m = second_km * 1000.0;
    if (!geodetic_) {
      if (model_ == model_kind::igrf) return igrf_.model().field(r_or_h_m, colat, lon).B_NEDgc;
      return dcm_NED_E<double>(colat, lon) *
             dipole_.field_E(position_E_from_spherical<double>(r_or_h_m, colat, lon));
    }
    // Geodetic latitude = 90 deg - colatitude: sin(lat) = cos(colat), cos(lat) = sin(colat),
    // taken from the colatitude itself so that 90 - colat is never rounded.
    const double st = std::sin(colat), ct = std::cos(colat);
    const double sp = std::sin(lon), cp = std::cos(lon);
    if (model_ == model_kind::igrf)
      return igrf_.model().field_geodetic_trig(ct, st, sp, cp, r_or_h_m).B_NEDgd;
    const geocentric_point<double> g =
        geocentric_from_geodetic_trig<double>(ct, st, sp, cp, r_or_h_m);
    // The geodetic NED frame is dcm_NED_E at the geodetic colatitude (dipole/geodetic.hpp).
    return dcm_NED_E_from_trig<double>(st, ct, sp, cp) * dipole_.field_E(g.r_E);
  }

  /// The secular variation and the gradient at the point of field_NED(), in its NED basis C:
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
    // colatitude, r_E from the ellipsoid (as in field_NED).
    const Matrix3<double> C = dcm_NED_E_from_trig<double>(st, ct, sp, cp);
    const Vector3<double> r_E =
        geodetic_ ? geocentric_from_geodetic_trig<double>(ct, st, sp, cp, r_or_h_m).r_E
                  : Vector3<double>(r_or_h_m * st * cp, r_or_h_m * st * sp, r_or_h_m * ct);
    ned_derivatives d;
    d.sv_T_per_yr = Vector3<double>::Constant(std::nan(""));
    d.G_T_m = Matrix3<double>::Constant(std::nan(""));
    const bool igrf = model_ == model_kind::igrf;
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
  model_kind model_;
  bool geodetic_;
  std::shared_ptr<const igrf_series<double>> series_;
  bool has_model_ = false;
  double year_ = 0;
  bool want_sv_ = false, want_gradient_ = false;
  // The field model with the derivatives asked for (47 KB; one per evaluator, reused per year).
  igrf_derivative_model<double> igrf_;
  vector_dipole<double> dipole_{0.0, Vector3<double>::Zero()};
  vector_dipole<double> dipole_rate_{0.0, Vector3<double>::Zero()};  // its field: the SV [T/yr]
};

}  // namespace dipole::app
