#pragma once
// The values of one sample along the report's circular orbit, as dipole-csv writes them per row:
// t, the field in the chosen frame (orbit, ECI or ECEF), its unit vector, and optionally its
// time derivative as an observer fixed in that frame sees it; from the closed-form dipole
// (orbit_field.hpp) or from a spherical-harmonic model along the same orbit. run_rows gives the
// rows of a run, t_k from the global sample index.

#include <cstddef>
#include <cstdint>

#include "dipole/dipole.hpp"
#include "dipole/igrf_batch.hpp"
#include "dipole/sh_model.hpp"

namespace dipole {

/// The frame of the field's components in a row.
enum class orbit_row_frame : unsigned char { orbit, eci, ecef };

/// The field and its rate, in the chosen frame, from the closed-form orbit-frame model:
///  - orbit: H_O and dH_O/dt, the derivative of the orbit-frame components (rate_O);
///  - eci:   B_N = dcm_NO H_O and dB_N/dt = dcm_NO (dH_O/dt + omega_ON_O x H_O), the rate an
///           inertial observer sees (rate_N_from_O, dipole/frames.hpp);
///  - ecef:  B_E = dcm_EN B_N and dB_E/dt = dcm_EN dB_N/dt - we z x B_E, the rate seen by an
///           observer fixed to the Earth (rate_E_from_N).
class dipole_rows {
 public:
  dipole_rows(const orbit_params<double>& p, orbit_row_frame frame, bool rate)
      : p_(p), model_(p), frame_(frame), rate_(rate) {}

  std::size_t columns() const noexcept { return rate_ ? 10 : 7; }

  void fill(double t, double* row) const noexcept {
    Vector3<double> H, dH = Vector3<double>::Zero();
    if (rate_) {
      model_.field_and_rate_O(t, H, dH);
    } else {
      H = model_.field_O(t);
    }
    if (frame_ != orbit_row_frame::orbit) {
      const state_N<double> s = circular_state_N(p_, t);
      const Matrix3<double> dcm_NO = dcm_ON(s.r_N, s.v_N).transpose();
      const Vector3<double> B_N = dcm_NO * H;
      Vector3<double> dB_N = Vector3<double>::Zero();
      if (rate_) dB_N = rate_N_from_O(dcm_NO, omega_ON_O(s.r_N, s.v_N), H, dH);
      if (frame_ == orbit_row_frame::eci) {
        H = B_N, dH = dB_N;
      } else {
        const double theta = earth_rotation_angle_rad(p_, t);
        const Matrix3<double> dcm = dcm_EN(theta);
        H = dcm * B_N;
        if (rate_) dH = rate_E_from_N(dcm, p_.earth_rate_rad_s, H, dB_N);
      }
    }
    const Vector3<double> u = unit_vector(H);
    row[0] = t;
    row[1] = H[0], row[2] = H[1], row[3] = H[2];
    row[4] = u[0], row[5] = u[1], row[6] = u[2];
    if (rate_) row[7] = dH[0], row[8] = dH[1], row[9] = dH[2];
  }

 private:
  orbit_params<double> p_;
  orbit_field_model<double> model_;
  orbit_row_frame frame_;
  bool rate_;
};

/// The same columns from the IGRF field along the same circular orbit: the satellite's inertial
/// state (circular_state_N), turned into the Earth-fixed frame at theta = theta0 + we t, the
/// field synthesised there (igrf_model::field_E) and rotated into the chosen frame. The model is
/// built once for its epoch and used for the whole run (the secular variation, <= ~0.02 nT per
/// hour, is below the model's own accuracy), so the rate columns are the time derivative of
/// these columns and carry no secular variation.
///
/// Rate, analytic: the Earth-fixed observer sees dB_E/dt = G_E v_E, G_E the model's gradient
/// (igrf_derivative_model::field_and_gradient_E) and v_E = dcm_EN v_N - we z x r_E the velocity
/// relative to the Earth (rate_E_from_N applied to the position); then eci: dB_N/dt = dcm_NE
/// dB_E/dt + we z x B_N, orbit: dB_O/dt = dcm_ON dB_N/dt - omega_ON_O x B_O (rate_in_turning_frame,
/// rate_O_from_N of dipole/frames.hpp). Error: the gradient's rounding, 64 eps of its scale sum_n
/// (n + 2)/r S_n (tests/test_igrf_gradient.cpp), times |v|, plus a few eps |B| w of the rotations
/// (w = w0 + |we|): about 1e-14 relative to the rate's size |B| w, and, unlike a difference in
/// time, no growth with |t| beyond the phase's own rounding in the state.
class igrf_rows {
 public:
  /// `model` has the gradient when rate is asked for.
  igrf_rows(const orbit_params<double>& p, const igrf_derivative_model<double>& model,
            orbit_row_frame frame, bool rate)
      : p_(p), model_(&model), frame_(frame), rate_(rate) {}
  /// The same rows from a model read at run time of any degree (dipole/sh_model.hpp: field_E,
  /// point by point, and with the rate field_and_gradient_E: the same rate, the same error
  /// bound scaled by the degree through the gradient's scale).
  igrf_rows(const orbit_params<double>& p, const sh_model<double>& model, orbit_row_frame frame,
            bool rate)
      : p_(p), sh_(&model), frame_(frame), rate_(rate) {}

  std::size_t columns() const noexcept { return rate_ ? 10 : 7; }

  void fill(double t, double* row) const noexcept {
    const state_N<double> s = circular_state_N(p_, t);
    const double theta = earth_rotation_angle_rad(p_, t);
    const Matrix3<double> dcm = dcm_EN(theta);
    const Vector3<double> r_E = dcm * s.r_N;
    // One synthesis: with the rate, B comes from the gradient's recursion too (not bit for bit
    // field_E's, which the rows without the rate keep).
    if (sh_) {
      fill_from(*sh_, t, s, theta, dcm, r_E, row);
    } else {
      fill_from(*model_, t, s, theta, dcm, r_E, row);
    }
  }

  /// The rows at the n <= max_block times t[j], `columns()` values each from rows + j * stride:
  /// fill()'s values, with the field of every row without the rate from one igrf_field_E_batch
  /// call (the vectorised synthesis: bit-identical to field_E on a build without FMA
  /// contraction, the default; within 2 x 32 eps |B| of it with -DDIPOLE_NATIVE=ON).
  static constexpr std::size_t max_block = 64;
  void fill_block(const double* t, std::size_t n, double* rows, std::size_t stride) const noexcept {
    if (rate_ || sh_ || n > max_block) {
      for (std::size_t j = 0; j < n; ++j) fill(t[j], rows + j * stride);
      return;
    }
    state_N<double> s[max_block];
    // x, y, z zeroed: GCC 12+ cannot see that the loop below writes the n it reads.
    double theta[max_block], x[max_block] = {}, y[max_block] = {}, z[max_block] = {};
    for (std::size_t j = 0; j < n; ++j) {
      s[j] = circular_state_N(p_, t[j]);
      theta[j] = earth_rotation_angle_rad(p_, t[j]);
      const Vector3<double> r_E = dcm_EN(theta[j]) * s[j].r_N;
      x[j] = r_E[0], y[j] = r_E[1], z[j] = r_E[2];
    }
    igrf_field_E_batch(model_->model(), n, x, y, z, x, y, z);  // in place: B_E over r_E
    for (std::size_t j = 0; j < n; ++j)
      finish(t[j], s[j], theta[j], Vector3<double>(x[j], y[j], z[j]), Vector3<double>::Zero(),
             rows + j * stride);
  }

 private:
  /// The row at t from `model` (igrf_derivative_model or sh_model) at r_E = dcm s.r_N.
  template <class Model>
  void fill_from(const Model& model, double t, const state_N<double>& s, double theta,
                 const Matrix3<double>& dcm, const Vector3<double>& r_E,
                 double* row) const noexcept {
    if (rate_) {
      const Vector3<double> v_E = rate_E_from_N(dcm, p_.earth_rate_rad_s, r_E, s.v_N);
      const field_and_gradient<double> fg = model.field_and_gradient_E(r_E);
      finish(t, s, theta, fg.B_E, fg.G_E * v_E, row);
    } else {
      finish(t, s, theta, model.field_E(r_E), Vector3<double>::Zero(), row);
    }
  }

  /// The row from B_E and dB_E/dt (zero without the rate) at t: the chosen frame, the unit
  /// vector.
  void finish(double t, const state_N<double>& s, double theta, Vector3<double> B,
              Vector3<double> dB, double* row) const noexcept {
    if (frame_ != orbit_row_frame::ecef) {
      const Matrix3<double> C_NE = dcm_NE(theta);
      const Vector3<double> B_N = C_NE * B;
      const Vector3<double> w_NE_N(0.0, 0.0, -p_.earth_rate_rad_s);  // N turning relative to E
      Vector3<double> dB_N = Vector3<double>::Zero();
      if (rate_) dB_N = rate_in_turning_frame(C_NE, w_NE_N, B_N, dB);
      if (frame_ == orbit_row_frame::eci) {
        B = B_N, dB = dB_N;
      } else {
        const Matrix3<double> dcm_ON_ = dcm_ON(s.r_N, s.v_N);
        B = dcm_ON_ * B_N;
        if (rate_) dB = rate_O_from_N(dcm_ON_, omega_ON_O(s.r_N, s.v_N), B, dB_N);
      }
    }
    const Vector3<double> u = unit_vector(B);
    row[0] = t;
    row[1] = B[0], row[2] = B[1], row[3] = B[2];
    row[4] = u[0], row[5] = u[1], row[6] = u[2];
    if (rate_) row[7] = dB[0], row[8] = dB[1], row[9] = dB[2];
  }

  orbit_params<double> p_;
  const igrf_derivative_model<double>* model_ = nullptr;
  const sh_model<double>* sh_ = nullptr;  // a run-time model instead of model_
  orbit_row_frame frame_;
  bool rate_;
};

/// The rows of a run: row k at t_k = t0 + (first_index + k) dt, from the spherical-harmonic rows
/// when `igrf` is given, else from the dipole's. t_k comes from the global index, never from an
/// accumulated sum, so a shard's row (--first-index) is the single run's, bit for bit.
class run_rows {
 public:
  /// The referenced rows must outlive this object.
  run_rows(const dipole_rows& dipole, const igrf_rows* igrf, double t0_s, double dt_s,
           std::int64_t first_index)
      : dipole_(dipole), igrf_(igrf), t0_s_(t0_s), dt_s_(dt_s), first_index_(first_index) {}

  std::size_t columns() const noexcept { return dipole_.columns(); }

  /// Rows k0 .. k0 + n - 1 (n <= igrf_rows::max_block), row k0 + j's values from
  /// rows + j * stride; with the spherical harmonics, one vectorised synthesis for them all.
  void fill(std::int64_t k0, std::size_t n, double* rows, std::size_t stride) const noexcept {
    double t[igrf_rows::max_block];
    for (std::size_t j = 0; j < n; ++j)
      t[j] = t0_s_ + double(first_index_ + k0 + std::int64_t(j)) * dt_s_;
    if (igrf_) {
      igrf_->fill_block(t, n, rows, stride);
    } else {
      for (std::size_t j = 0; j < n; ++j) dipole_.fill(t[j], rows + j * stride);
    }
  }

 private:
  const dipole_rows& dipole_;
  const igrf_rows* igrf_;
  double t0_s_, dt_s_;
  std::int64_t first_index_;
};

}  // namespace dipole
