#pragma once
// A spherical-harmonic model from data at run time: a coefficient table of any degree up to
// sh_max_degree<S> (WMMHR2025's 133, a national model, IGRF-15, an older WMM), owned by the
// program that read it (dipole/io/sh_coefficient_file.hpp reads the files), and the model at one
// decimal year made from it, evaluated by the same synthesis routine as the compiled-in sets
// (igrf_model::synthesise_sets_E), so that a compiled-in set read from its file gives the same
// numbers to the bit (tests/test_sh_model.cpp).
//
// Storage (docs/style.md, "Run-time storage"): a run-time table and a run-time model own heap
// storage sized by the degree, allocated once when they are made (make_sh_coefficient_table,
// make_sh_model, rebuild to a higher degree, a copy) with new (std::nothrow): a failed allocation
// is a status (igrf_problem::allocation_failed), never an exception. Evaluation is const,
// noexcept, allocates nothing and uses no scratch outside its own stack frame (a few sums), so
// one model may be evaluated from many threads at once.
//
// The degree limit and why: the synthesis runs the unnormalised V/W recursions of Montenbruck &
// Gill (igrf_model.hpp), whose sectoral terms V_mm ~ (2m - 1)!! (a/r)^(m+1) sin^m(th) grow
// fastest; the field of degree N needs m = N + 1. In double (and long double) N <= 140:
// 281!! = 2.5e284, so nothing overflows for r >= 0.68 a (10^23.8 of headroom spread over
// (a/r)^142), i.e. everywhere above 4300 km from the centre. In float N <= 20: 41!! = 1.3e25 of
// 3.4e38, so r >= 0.25 a; and the smallest folded weight, s_NN x 0.01 nT = 1.6e-35 T, stays a
// normal float. Near a pole the sectoral terms of high order underflow (sin^m th below 1e-308);
// their true contribution is below the smallest double times the field's scale, so B_E stays
// exact to rounding and B_NED keeps its limit along the meridian (tests/test_sh_model.cpp checks
// colatitudes 0, 1e-9, 1e-6 and 1e-3 degrees at degree 133).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <memory>
#include <new>
#include <type_traits>

#include "dipole/detail/igrf_factors.hpp"
#include "dipole/detail/sh_circle.hpp"
#include "dipole/geodetic.hpp"
#include "dipole/igrf_batch.hpp"
#include "dipole/igrf_coefficients.hpp"
#include "dipole/igrf_derivatives.hpp"
#include "dipole/igrf_model.hpp"
#include "dipole/ned.hpp"
#include "dipole/result.hpp"
#include "dipole/scalar.hpp"

namespace dipole {

/// The highest degree a run-time model of scalar S evaluates (see the header comment: the
/// sectoral terms' range).
template <class S>
inline constexpr int sh_max_degree = sizeof(S) < sizeof(double) ? 20 : 140;

/// Why a run-time coefficient table could not be made.
enum class sh_table_problem : unsigned char {
  none,
  degree_out_of_range,  ///< max_degree outside [1, 255], or a row's n outside [1, max_degree]
  order_out_of_range,   ///< a row's m outside [0, n], or an 'h' row with m = 0
  bad_kind,             ///< a row's kind is neither 'g' nor 'h'
  duplicate_row,        ///< two rows for the same (kind, n, m)
  bad_epochs,           ///< no epoch, or several with a step <= 0
  bad_years,            ///< valid_until or warn_after before the last epoch, or not finite
  bad_radius,           ///< the reference radius is not finite and positive
  value_not_finite,     ///< a coefficient is NaN or infinite
  allocation_failed     ///< the table's storage could not be allocated
};

/// The problem in words.
constexpr const char* to_string(sh_table_problem p) noexcept {
  switch (p) {
    case sh_table_problem::none: return "ok";
    case sh_table_problem::degree_out_of_range:
      return "the degree must be in [1, 255] and every row's n in [1, the set's degree]";
    case sh_table_problem::order_out_of_range:
      return "every row's m must be in [0, n] (and > 0 for an h row)";
    case sh_table_problem::bad_kind: return "every row's kind must be 'g' or 'h'";
    case sh_table_problem::duplicate_row: return "a coefficient (kind, n, m) appears twice";
    case sh_table_problem::bad_epochs:
      return "a set needs at least one epoch, and a positive step between several";
    case sh_table_problem::bad_years:
      return "valid_until and warn_after must be finite and not before the last epoch";
    case sh_table_problem::bad_radius: return "the reference radius must be finite and > 0";
    case sh_table_problem::value_not_finite: return "every coefficient must be finite";
    case sh_table_problem::allocation_failed: return "the table's storage could not be allocated";
  }
  return "unknown";
}

/// A failed table: the problem and the row it was found at (-1 if none).
struct sh_table_status {
  sh_table_problem problem = sh_table_problem::none;
  int row = -1;  ///< the offending row (0-based), or -1
  constexpr bool ok() const noexcept { return problem == sh_table_problem::none; }
};

/// A coefficient set owned at run time: a deep copy of a set described by pointers (a file just
/// read), so that set() stays valid as long as this object does. Copying copies the storage
/// (and may fail: check ok()); moving keeps it. A default-constructed table is empty (not ok).
class sh_coefficient_table {
 public:
  sh_coefficient_table() noexcept = default;
  /// A move leaves `other` empty (its set() would point into this table's storage).
  sh_coefficient_table(sh_coefficient_table&& other) noexcept { take(other); }
  sh_coefficient_table& operator=(sh_coefficient_table&& other) noexcept {
    if (this != &other) take(other);
    return *this;
  }
  sh_coefficient_table(const sh_coefficient_table& other) noexcept {
    if (other.ok()) status_ = copy_from(other.set_);
  }
  sh_coefficient_table& operator=(const sh_coefficient_table& other) noexcept {
    if (this != &other) {
      sh_coefficient_table copy(other);
      *this = std::move(copy);
    }
    return *this;
  }

  /// The set, pointing into this table's storage (valid while the table lives, unmoved).
  const igrf_coefficient_set& set() const noexcept { return set_; }
  const sh_table_status& status() const noexcept { return status_; }
  bool ok() const noexcept { return status_.ok() && set_.num_rows > 0; }

 private:
  friend result<sh_coefficient_table, sh_table_status> make_sh_coefficient_table(
      const igrf_coefficient_set& set) noexcept;

  void take(sh_coefficient_table& o) noexcept {
    names_ = std::move(o.names_);
    kind_ = std::move(o.kind_);
    degree_ = std::move(o.degree_);
    order_ = std::move(o.order_);
    values_ = std::move(o.values_);
    set_ = o.set_;
    status_ = o.status_;
    o.set_ = igrf_coefficient_set{};
    o.status_ = sh_table_status{sh_table_problem::degree_out_of_range, -1};
  }

  static sh_table_status check(const igrf_coefficient_set& s) noexcept {
    sh_table_status st;
    const auto fail = [&](sh_table_problem p, int row) {
      st.problem = p;
      st.row = row;
      return st;
    };
    if (s.max_degree < 1 || s.max_degree > 255 || s.num_rows < 1)
      return fail(sh_table_problem::degree_out_of_range, -1);
    if (s.num_epochs < 1 || (s.num_epochs > 1 && s.epoch_step_years <= 0))
      return fail(sh_table_problem::bad_epochs, -1);
    const long double last = s.last_epoch_year();
    if (!std::isfinite(s.valid_until_year) || !std::isfinite(s.warn_after_year) ||
        !std::isfinite(s.default_epoch_year) ||
        static_cast<long double>(s.valid_until_year) < last ||
        static_cast<long double>(s.warn_after_year) < last)
      return fail(sh_table_problem::bad_years, -1);
    if (!std::isfinite(s.reference_radius_m) || !(s.reference_radius_m > 0.0L))
      return fail(sh_table_problem::bad_radius, -1);
    for (int row = 0; row < s.num_rows; ++row) {
      const int n = s.degree[row], m = s.order[row];
      if (n < 1 || n > s.max_degree) return fail(sh_table_problem::degree_out_of_range, row);
      if (s.kind[row] != 'g' && s.kind[row] != 'h') return fail(sh_table_problem::bad_kind, row);
      if (m > n || (s.kind[row] == 'h' && m == 0))
        return fail(sh_table_problem::order_out_of_range, row);
      for (int c = 0; c <= s.num_epochs; ++c)
        if (!std::isfinite(s.values_nT[row * (s.num_epochs + 1) + c]))
          return fail(sh_table_problem::value_not_finite, row);
    }
    // Duplicates: one flag per (kind, n, m), allocated for the check only.
    const std::size_t slots = 2 * static_cast<std::size_t>(detail::tri(s.max_degree + 1, 0));
    const std::unique_ptr<bool[]> seen(new (std::nothrow) bool[slots]());
    if (!seen) return fail(sh_table_problem::allocation_failed, -1);
    for (int row = 0; row < s.num_rows; ++row) {
      const std::size_t k = 2 * static_cast<std::size_t>(detail::tri(s.degree[row], s.order[row])) +
                            (s.kind[row] == 'h' ? 1U : 0U);
      if (seen[k]) return fail(sh_table_problem::duplicate_row, row);
      seen[k] = true;
    }
    return st;
  }

  sh_table_status copy_from(const igrf_coefficient_set& s) noexcept {
    sh_table_status st;
    const auto rows = static_cast<std::size_t>(s.num_rows);
    const std::size_t values = rows * static_cast<std::size_t>(s.num_epochs + 1);
    const std::size_t name_len = std::strlen(s.name) + 1,
                      display_len = std::strlen(s.display_name) + 1;
    names_.reset(new (std::nothrow) char[name_len + display_len]);
    kind_.reset(new (std::nothrow) char[rows]);
    degree_.reset(new (std::nothrow) unsigned char[rows]);
    order_.reset(new (std::nothrow) unsigned char[rows]);
    values_.reset(new (std::nothrow) long double[values]);
    if (!names_ || !kind_ || !degree_ || !order_ || !values_) {
      set_ = igrf_coefficient_set{};
      st.problem = sh_table_problem::allocation_failed;
      return st;
    }
    std::memcpy(names_.get(), s.name, name_len);
    std::memcpy(names_.get() + name_len, s.display_name, display_len);
    std::copy(s.kind, s.kind + rows, kind_.get());
    std::copy(s.degree, s.degree + rows, degree_.get());
    std::copy(s.order, s.order + rows, order_.get());
    std::copy(s.values_nT, s.values_nT + values, values_.get());
    set_ = s;
    set_.name = names_.get();
    set_.display_name = names_.get() + name_len;
    set_.kind = kind_.get();
    set_.degree = degree_.get();
    set_.order = order_.get();
    set_.values_nT = values_.get();
    return st;
  }

  std::unique_ptr<char[]> names_, kind_;
  std::unique_ptr<unsigned char[]> degree_, order_;
  std::unique_ptr<long double[]> values_;
  igrf_coefficient_set set_{};
  sh_table_status status_{sh_table_problem::degree_out_of_range, -1};
};

using sh_table_result = result<sh_coefficient_table, sh_table_status>;

/// Checks `set` (every row's n, m and kind, no duplicate, finite values, a sensible time line
/// and radius) and copies it into storage of its own. Rows may come in any order and a missing
/// (n, m) counts as zero (the file readers insist on complete tables themselves).
inline sh_table_result make_sh_coefficient_table(const igrf_coefficient_set& set) noexcept {
  sh_table_result out;
  out.error = sh_coefficient_table::check(set);
  if (out.error.ok()) out.error = out.value.copy_from(set);
  if (out.error.ok()) out.value.status_ = out.error;
  return out;
}

/// The time derivative of the field beside the field, from one synthesis.
template <class S>
struct sh_field_and_rate {
  Vector3<S> B_E;      ///< the field [T], Earth-fixed components
  Vector3<S> dB_dt_E;  ///< its secular variation at fixed position [T/yr], the set's time rule
};

/// The field of a run-time coefficient set (any degree up to sh_max_degree<S>) at one decimal
/// year: igrf_model's interface and accuracy class, with storage sized by the degree at
/// construction (about 4 (N + 2)(N + 3) numbers for the field, as many for the rate and
/// 9 (N + 3)(N + 4) for the gradient and as many for the rate's gradient: 3.9 MB in double at
/// degree 133). The weights are folded
/// exactly as igrf_model folds them and summed by the same routine, so a set equal to a
/// compiled-in one gives its numbers to the bit. Every model has:
///   - the secular variation (field_and_rate_E: the rate weights on the same recursion, summed to
///     the highest degree with a nonzero rate);
///   - the gradient (field_and_gradient_E: igrf_derivative_model's fold and synthesis, at the
///     model's own layout), and that of the secular variation (rate_and_rate_gradient_E);
///   - a batch (field_E_batch, field_and_rate_E_batch: igrf_batch.hpp's lane kernel, bit for bit
///     the one-point path; 9x faster than it at degree 133 with AVX-512, bench/bench_sh_model.cpp);
///   - the field along a circle of latitude (field_circle_E, field_and_rate_circle_E: a grid's
///     row, the Legendre part once per circle; ~270x the one-point path for a 1440-point row).
/// Rounding: the one-point path and the batch within 4 N eps of the sum of the terms'
/// magnitudes (measured at degree 133: 1.4e-14 |B| from GeographicLib); the circle adds the
/// rotation's, within (4 (N + 2)(1 + 2 sqrt(N + 2))) eps of the field's maximum on the circle
/// (detail/sh_circle.hpp; measured ~1e-16 of the degree bound, tests/test_sh_model_fast.cpp).
template <class S>
class sh_model {
  static_assert(std::is_floating_point_v<S>, "dipole: sh_model needs a floating-point scalar");

 public:
  using scalar = S;

  /// A model not built yet (status not_built): every field is NaN.
  sh_model() noexcept { clear(igrf_problem::not_built); }
  /// A move leaves `o` not built.
  sh_model(sh_model&& o) noexcept { take(o); }
  sh_model& operator=(sh_model&& o) noexcept {
    if (this != &o) take(o);
    return *this;
  }
  /// A deep copy (allocates; on failure the copy reports allocation_failed).
  sh_model(const sh_model& o) noexcept { *this = o; }
  sh_model& operator=(const sh_model& o) noexcept {
    if (this == &o) return *this;
    if (o.capacity_ < 0) {  // a model that never got storage
      clear(o.status_.problem);
      return *this;
    }
    if (!allocate(o.capacity_)) {
      clear(igrf_problem::allocation_failed);
      return *this;
    }
    std::copy(o.terms_.get(), o.terms_.get() + size_terms(capacity_), terms_.get());
    std::copy(o.rate_terms_.get(), o.rate_terms_.get() + size_terms(capacity_), rate_terms_.get());
    std::copy(o.grad_.get(), o.grad_.get() + size_grad(capacity_), grad_.get());
    std::copy(o.rate_grad_.get(), o.rate_grad_.get() + size_grad(capacity_), rate_grad_.get());
    std::copy(o.g_.get(), o.g_.get() + size_coeffs(capacity_), g_.get());
    std::copy(o.h_.get(), o.h_.get() + size_coeffs(capacity_), h_.get());
    a_ = o.a_;
    year_ = o.year_;
    max_degree_ = o.max_degree_;
    rate_degree_ = o.rate_degree_;
    status_ = o.status_;
    std::memcpy(name_, o.name_, sizeof name_);
    return *this;
  }

  /// The field [T] in Earth-fixed components at the Earth-fixed position r_E [m].
  Vector3<S> field_E(const Vector3<S>& r_E) const noexcept {
    if (!status_.ok()) return nan3();
    return igrf_model<S>::template synthesise_sets_E<1>(
        terms_.get(), {terms_.get()}, a_, max_degree_, r_E[0], r_E[1], r_E[2], capacity_)[0];
  }

  /// The field [T] and its secular variation [T/yr] at fixed r_E [m]. The rate's sums stop at
  /// the highest degree with a nonzero rate (WMMHR2025's 15 of 133): the terms above add exact
  /// zeros, so the numbers are those of a full-degree pass, in a few per cent of its time.
  sh_field_and_rate<S> field_and_rate_E(const Vector3<S>& r_E) const noexcept {
    if (!status_.ok()) return {nan3(), nan3()};
    return {field_E(r_E), igrf_model<S>::template synthesise_sets_E<1>(
                              terms_.get(), {rate_terms_.get()}, a_, rate_degree_, r_E[0], r_E[1],
                              r_E[2], capacity_)[0]};
  }

  /// As igrf_model::field: geocentric radius [m], colatitude and east longitude [rad].
  geocentric_ned_field<S> field(const S& radius_m, const S& colat_rad,
                                const S& lon_rad) const noexcept {
    using std::cos;
    using std::sin;
    return field_trig(radius_m, sin(colat_rad), cos(colat_rad), sin(lon_rad), cos(lon_rad));
  }
  /// As igrf_model::field_trig.
  geocentric_ned_field<S> field_trig(const S& radius_m, const S& sin_colat, const S& cos_colat,
                                     const S& sin_lon, const S& cos_lon) const noexcept {
    geocentric_ned_field<S> f;
    f.B_E = field_E(Vector3<S>(radius_m * sin_colat * cos_lon, radius_m * sin_colat * sin_lon,
                               radius_m * cos_colat));
    f.B_NEDgc = dcm_NED_E_from_trig<S>(sin_colat, cos_colat, sin_lon, cos_lon) * f.B_E;
    return f;
  }
  /// As igrf_model::field_NEDgc.
  Vector3<S> field_NEDgc(const S& radius_m, const S& colat_rad, const S& lon_rad) const noexcept {
    return field(radius_m, colat_rad, lon_rad).B_NEDgc;
  }
  /// As igrf_model::field_geodetic (WGS84 geodetic NED).
  geodetic_ned_field<S> field_geodetic(const geodetic_position<S>& p) const noexcept {
    using std::cos;
    using std::sin;
    return field_geodetic_trig(sin(p.lat_rad), cos(p.lat_rad), sin(p.lon_rad), cos(p.lon_rad),
                               p.height_m);
  }
  /// As igrf_model::field_geodetic_trig.
  geodetic_ned_field<S> field_geodetic_trig(const S& sin_lat, const S& cos_lat, const S& sin_lon,
                                            const S& cos_lon, const S& height_m) const noexcept {
    const geocentric_point<S> g =
        geocentric_from_geodetic_trig<S>(sin_lat, cos_lat, sin_lon, cos_lon, height_m);
    geodetic_ned_field<S> f;
    f.B_E = field_E(g.r_E);
    f.B_NEDgd = dcm_NED_E_from_trig<S>(cos_lat, sin_lat, sin_lon, cos_lon) * f.B_E;
    return f;
  }

  /// The field [T] and its gradient G = dB/dr [T/m] (symmetric, trace-free) in Earth-fixed
  /// components at r_E [m]: igrf_derivative_model::field_and_gradient_E at any degree (one
  /// recursion to degree N + 2 on the gradient weights folded at build time; the same operations
  /// as the compiled-in sets', detail::sh_synthesise_gradient_E), pole-safe.
  field_and_gradient<S> field_and_gradient_E(const Vector3<S>& r_E) const noexcept {
    if (!status_.ok()) return {nan3(), Matrix3<S>::Constant(std::numeric_limits<S>::quiet_NaN())};
    return detail::sh_synthesise_gradient_E<S>(grad_.get(), a_, max_degree_, capacity_, r_E[0],
                                               r_E[1], r_E[2]);
  }

  /// The secular variation dB/dt [T/yr] and its gradient dG/dt [T/(m yr)] at fixed r_E [m]: the
  /// gradient's fold and synthesis on the rate weights (the field is linear in the coefficients,
  /// so d/dt commutes with d/dr), summed to the rate's own degree as field_and_rate_E. A model
  /// of a set's epoch T_k then has G(t) = G(T_k) + (t - T_k) dG/dt on the segment
  /// (trajectory_sh_model). Its dB/dt is not field_and_rate_E's bits (another recursion).
  field_and_gradient<S> rate_and_rate_gradient_E(const Vector3<S>& r_E) const noexcept {
    if (!status_.ok()) return {nan3(), Matrix3<S>::Constant(std::numeric_limits<S>::quiet_NaN())};
    return detail::sh_synthesise_gradient_E<S>(rate_grad_.get(), a_, rate_degree_, capacity_,
                                               r_E[0], r_E[1], r_E[2]);
  }

  /// field_E at `count` Earth-fixed points (x_m[k], y_m[k], z_m[k]) [m] into (Bx_T[k], By_T[k],
  /// Bz_T[k]): igrf_field_E_batch's lane kernel on this model's layout (many points in lock-step,
  /// the widest kernel the processor runs), the same operations in the same order as field_E, so
  /// bit for bit field_E on a build without FMA contraction. Aliasing as igrf_field_E_batch. No
  /// allocation.
  void field_E_batch(std::size_t count, const S* x_m, const S* y_m, const S* z_m, S* Bx_T, S* By_T,
                     S* Bz_T) const noexcept {
    S* const out[1][3] = {{Bx_T, By_T, Bz_T}};
    if (!status_.ok()) return fill_nan<1>(count, out);
    const igrf_synthesis_input<S, 1> in{terms_.get(), {terms_.get()}, a_, max_degree_, capacity_};
    igrf_sets_E_batch_at<S, 1>(igrf_batch_level(), in, count, x_m, y_m, z_m, out);
  }

  /// field_and_rate_E at `count` points: B into (Bx_T, By_T, Bz_T)[k], dB/dt [T/yr] into
  /// (dBx, dBy, dBz)[k] (bit for bit field_and_rate_E without FMA contraction). Unlike
  /// field_E_batch's, these outputs must not overlap the inputs (two passes read them).
  void field_and_rate_E_batch(std::size_t count, const S* x_m, const S* y_m, const S* z_m, S* Bx_T,
                              S* By_T, S* Bz_T, S* dBx_T_yr, S* dBy_T_yr,
                              S* dBz_T_yr) const noexcept {
    S* const out[2][3] = {{Bx_T, By_T, Bz_T}, {dBx_T_yr, dBy_T_yr, dBz_T_yr}};
    if (!status_.ok()) return fill_nan<2>(count, out);
    // Two passes, the rate's to its own degree (field_and_rate_E), then the field's.
    S* const field[1][3] = {{Bx_T, By_T, Bz_T}};
    S* const rate[1][3] = {{dBx_T_yr, dBy_T_yr, dBz_T_yr}};
    const igrf_synthesis_input<S, 1> f{terms_.get(), {terms_.get()}, a_, max_degree_, capacity_};
    const igrf_synthesis_input<S, 1> r{
        terms_.get(), {rate_terms_.get()}, a_, rate_degree_, capacity_};
    const simd_level level = igrf_batch_level();
    igrf_sets_E_batch_at<S, 1>(level, r, count, x_m, y_m, z_m, rate);
    igrf_sets_E_batch_at<S, 1>(level, f, count, x_m, y_m, z_m, field);
  }

  /// The field [T] in Earth-fixed components at `count` points of one circle of latitude: the
  /// points (rho_m cos l_k, rho_m sin l_k, z_m) [m], given by cos_lon[k] = cos l_k and sin_lon[k]
  /// = sin l_k (a row of a grid: one radius and colatitude, any longitudes). The Legendre part
  /// is computed once for the circle (detail/sh_circle.hpp: O(N^2)), then each point costs
  /// O(N), so a row of 1440 points costs 1/270 of field_E's time a point at degree 133
  /// (bench/bench_sh_model.cpp). Not bit for bit field_E: within (4 (N + 2)(1 + 2 sqrt(N + 2)) +
  /// 4 N) eps of the field's size bound (detail/sh_circle.hpp). No allocation (the column sums,
  /// 6.8 KB a set in double, on the stack).
  void field_circle_E(const S& rho_m, const S& z_m, std::size_t count, const S* cos_lon,
                      const S* sin_lon, S* Bx_T, S* By_T, S* Bz_T) const noexcept {
    S* const out[1][3] = {{Bx_T, By_T, Bz_T}};
    if (!status_.ok()) return fill_nan<1>(count, out);
    detail::sh_circle_sums<S, 1> c;
    const S* const w[1] = {terms_.get()};
    detail::sh_circle_columns<S, 1>(terms_.get(), w, a_, max_degree_, capacity_, rho_m, z_m, c);
    circle_points<1>(c, count, cos_lon, sin_lon, out);
  }

  /// field_circle_E with the secular variation [T/yr] beside the field (its sums to its own
  /// degree, as field_and_rate_E).
  void field_and_rate_circle_E(const S& rho_m, const S& z_m, std::size_t count, const S* cos_lon,
                               const S* sin_lon, S* Bx_T, S* By_T, S* Bz_T, S* dBx_T_yr,
                               S* dBy_T_yr, S* dBz_T_yr) const noexcept {
    S* const out[2][3] = {{Bx_T, By_T, Bz_T}, {dBx_T_yr, dBy_T_yr, dBz_T_yr}};
    if (!status_.ok()) return fill_nan<2>(count, out);
    // The field's circle, then the rate's to its own degree (field_and_rate_E).
    S* const field[1][3] = {{Bx_T, By_T, Bz_T}};
    S* const rate[1][3] = {{dBx_T_yr, dBy_T_yr, dBz_T_yr}};
    detail::sh_circle_sums<S, 1> c;
    const S* const wf[1] = {terms_.get()};
    detail::sh_circle_columns<S, 1>(terms_.get(), wf, a_, max_degree_, capacity_, rho_m, z_m, c);
    circle_points<1>(c, count, cos_lon, sin_lon, field);
    const S* const wr[1] = {rate_terms_.get()};
    detail::sh_circle_columns<S, 1>(terms_.get(), wr, a_, rate_degree_, capacity_, rho_m, z_m, c);
    circle_points<1>(c, count, cos_lon, sin_lon, rate);
  }

  /// The interpolated Schmidt semi-normalised g_n^m [T] (0 outside the model, NaN if not built).
  S g_T(int n, int m) const noexcept { return coefficient(g_.get(), n, m); }
  /// The interpolated h_n^m [T] (0 for m = 0).
  S h_T(int n, int m) const noexcept { return coefficient(h_.get(), n, m); }
  int max_degree() const noexcept { return max_degree_; }
  double decimal_year() const noexcept { return year_; }
  const S& reference_radius_m() const noexcept { return a_; }
  const igrf_status& status() const noexcept { return status_; }
  bool ok() const noexcept { return status_.ok(); }
  /// The set's name as it came (copied: the model outlives its table).
  const char* set_name() const noexcept { return name_; }

  /// Rebuilds in place for `set` at decimal_year, truncated at max_degree (make_igrf_model's
  /// rules, and degree <= sh_max_degree<S>). Allocates only if max_degree exceeds every degree
  /// this model was built for before.
  igrf_status rebuild(double decimal_year, int max_degree,
                      const igrf_coefficient_set& set) noexcept {
    igrf_status st = check_igrf_request(static_cast<long double>(decimal_year), max_degree, set);
    if (st.ok() && max_degree > sh_max_degree<S>) st.problem = igrf_problem::set_degree_unsupported;
    if (st.ok() && max_degree > capacity_ && !allocate(max_degree))
      st.problem = igrf_problem::allocation_failed;
    if (!st.ok()) {
      clear(st.problem);
      return status_ = st;
    }
    status_ = st;
    max_degree_ = max_degree;
    year_ = decimal_year;
    a_ = scalar_cast<S>(set.reference_radius_m);
    const std::size_t len = std::min(std::strlen(set.name), sizeof name_ - 1);
    std::memcpy(name_, set.name, len);
    name_[len] = '\0';
    using W = wide;
    const igrf_time_point when(set, static_cast<long double>(decimal_year));
    fold(
        set, true, [&](int row) { return when.value_T<W>(set, row); }, true);
    // The gradient weights from the field's before their rounding to S (igrf_derivative_model's
    // rule): wide_acc_ holds them until the rate's fold.
    fold_gradient(grad_.get(), max_degree_);
    rate_degree_ = 1;
    fold(
        set, false, [&](int row) { return when.rate_T_per_yr<W>(set, row); }, false);
    fold_gradient(rate_grad_.get(), rate_degree_);  // the fold left the rate weights in acc
    return st;
  }
  igrf_status rebuild(double decimal_year, const igrf_coefficient_set& set) noexcept {
    return rebuild(decimal_year, std::min(set.max_degree, sh_max_degree<S>), set);
  }

 private:
  using wide = typename detail::igrf_factors<S>::wide;
  static constexpr int TS = detail::igrf_term_size;

  /// The gradient layout `u` (grad_ or rate_grad_) from the weights the last fold accumulated
  /// (the field's: terms_ or wide_acc_; the rate's: rate_terms_ or wide_acc_), for a sum to
  /// `degree`.
  void fold_gradient(S* u, int degree) noexcept {
    using W = wide;
    if constexpr (std::is_same_v<S, W>) {
      detail::sh_fold_gradient<S, W>(u == grad_.get() ? terms_.get() : rate_terms_.get(), u, a_,
                                     degree, capacity_);
    } else {
      detail::sh_fold_gradient<S, W>(wide_acc_.get(), wide_grad_.get(), static_cast<W>(a_), degree,
                                     capacity_);
      const std::size_t ng = size_grad(capacity_);
      for (std::size_t k = 0; k < ng; ++k) u[k] = static_cast<S>(wide_grad_[k]);
    }
  }

  void take(sh_model& o) noexcept {
    terms_ = std::move(o.terms_);
    rate_terms_ = std::move(o.rate_terms_);
    grad_ = std::move(o.grad_);
    rate_grad_ = std::move(o.rate_grad_);
    wide_grad_ = std::move(o.wide_grad_);
    g_ = std::move(o.g_);
    h_ = std::move(o.h_);
    schmidt_ = std::move(o.schmidt_);
    wide_acc_ = std::move(o.wide_acc_);
    capacity_ = o.capacity_;
    a_ = o.a_;
    year_ = o.year_;
    max_degree_ = o.max_degree_;
    rate_degree_ = o.rate_degree_;
    status_ = o.status_;
    std::memcpy(name_, o.name_, sizeof name_);
    o.capacity_ = -1;
    o.clear(igrf_problem::not_built);
  }

  static std::size_t size_terms(int degree) noexcept {
    return static_cast<std::size_t>(TS) * static_cast<std::size_t>(detail::sh_num_terms(degree));
  }
  static std::size_t size_grad(int degree) noexcept {
    return static_cast<std::size_t>(detail::sh_grad_size(degree));
  }
  static std::size_t size_coeffs(int degree) noexcept {
    return static_cast<std::size_t>(detail::tri(degree + 1, 0));
  }
  static Vector3<S> nan3() noexcept {
    return Vector3<S>::Constant(std::numeric_limits<S>::quiet_NaN());
  }

  template <std::size_t NW>
  static void fill_nan(std::size_t count, S* const (&out)[NW][3]) noexcept {
    for (std::size_t s = 0; s < NW; ++s)
      for (std::size_t i = 0; i < 3; ++i)
        std::fill(out[s][i], out[s][i] + count, std::numeric_limits<S>::quiet_NaN());
  }

  /// The circle's per-point sums on the widest kernel the processor runs (as igrf_batch.hpp
  /// picks its lane kernels; every level performs the same operations, no FMA contraction).
  template <std::size_t NW>
  static void circle_points(const detail::sh_circle_sums<S, NW>& c, std::size_t count,
                            const S* cos_lon, const S* sin_lon, S* const (&out)[NW][3]) noexcept {
#if DIPOLE_BATCH_MULTIVERSION
    switch (igrf_batch_level()) {
      case simd_level::avx512:
        detail::sh_circle_points_avx512<S, NW>(c, count, cos_lon, sin_lon, out);
        return;
      case simd_level::avx2:
        detail::sh_circle_points_avx2<S, NW>(c, count, cos_lon, sin_lon, out);
        return;
      default: break;
    }
#endif
    detail::sh_circle_points<S, NW, igrf_batch_default_lanes<S>>(c, count, cos_lon, sin_lon, out);
  }

  /// Storage for degree `degree` (the layout's storage degree), and the Schmidt factors, which
  /// the fold reuses at every rebuild (schmidt() is ~1000 long double operations at degree 133).
  bool allocate(int degree) noexcept {
    const std::size_t nt = size_terms(degree), nc = size_coeffs(degree);
    terms_.reset(new (std::nothrow) S[nt]);
    rate_terms_.reset(new (std::nothrow) S[nt]);
    grad_.reset(new (std::nothrow) S[size_grad(degree)]);
    rate_grad_.reset(new (std::nothrow) S[size_grad(degree)]);
    g_.reset(new (std::nothrow) S[nc]);
    h_.reset(new (std::nothrow) S[nc]);
    schmidt_.reset(new (std::nothrow) long double[nc]);
    if constexpr (!std::is_same_v<S, wide>) {
      wide_acc_.reset(new (std::nothrow) wide[nt]);
      wide_grad_.reset(new (std::nothrow) wide[size_grad(degree)]);
    }
    const bool ok = terms_ && rate_terms_ && grad_ && rate_grad_ && g_ && h_ && schmidt_ &&
                    (std::is_same_v<S, wide> || (wide_acc_ != nullptr && wide_grad_ != nullptr));
    if (!ok) {
      capacity_ = -1;
      terms_.reset();
      rate_terms_.reset();
      grad_.reset();
      rate_grad_.reset();
      wide_grad_.reset();
      g_.reset();
      h_.reset();
      schmidt_.reset();
      wide_acc_.reset();
      return false;
    }
    capacity_ = degree;
    for (int n = 0; n <= degree; ++n)
      for (int m = 0; m <= n; ++m)
        schmidt_[static_cast<std::size_t>(detail::tri(n, m))] =
            detail::igrf_factors<S>::schmidt(n, m);
    return true;
  }

  void clear(igrf_problem why) noexcept {
    a_ = std::numeric_limits<S>::quiet_NaN();
    year_ = std::numeric_limits<double>::quiet_NaN();
    max_degree_ = 0;
    rate_degree_ = 1;
    status_ = igrf_status{};
    status_.problem = why;
    name_[0] = '\0';
  }

  S coefficient(const S* c, int n, int m) const noexcept {
    if (!status_.ok()) return std::numeric_limits<S>::quiet_NaN();
    if (n < 1 || n > max_degree_ || m < 0 || m > n) return S(0);
    return c[static_cast<std::size_t>(detail::tri(n, m))];
  }

  /// igrf_model::fold at run time (the same products and sums, so the same bits): the field's
  /// terms (with recursion factors, and g, h) or the rate's (weights only).
  template <class Value>
  void fold(const igrf_coefficient_set& set, bool field, Value&& value_T,
            bool keep_coefficients) noexcept {
    using F = detail::igrf_factors<S>;
    using W = wide;
    S* t = field ? terms_.get() : rate_terms_.get();
    const std::size_t nt = size_terms(capacity_);
    std::fill(t, t + nt, S(0));
    if (field) F::set_recursion_factors(t, capacity_);
    if (keep_coefficients) {
      std::fill(g_.get(), g_.get() + size_coeffs(capacity_), S(0));
      std::fill(h_.get(), h_.get() + size_coeffs(capacity_), S(0));
    }
    W* acc = nullptr;
    if constexpr (std::is_same_v<S, W>) {
      acc = t;
    } else {
      acc = wide_acc_.get();
      std::fill(acc, acc + nt, W(0));
    }
    for (int row = 0; row < set.num_rows; ++row) {
      const int n = set.degree[row];
      if (n > max_degree_) continue;
      const int m = set.order[row];
      const int i = detail::tri(n, m);
      const bool is_g = set.kind[row] == 'g';
      const W v = value_T(row);
      if (!field && v != W(0)) rate_degree_ = std::max(rate_degree_, n);
      if (keep_coefficients) (is_g ? g_ : h_)[static_cast<std::size_t>(i)] = static_cast<S>(v);
      typename F::scatter sg, sh;
      F::make_scatter_pair_from(n, m, capacity_, schmidt_[static_cast<std::size_t>(i)], sg, sh);
      const typename F::scatter& sc = is_g ? sg : sh;
      for (int e = 0; e < sc.count; ++e) acc[sc.slot[e]] += sc.factor[e] * v;
    }
    if constexpr (!std::is_same_v<S, W>) {
      for (std::size_t k = 0; k < nt; ++k)
        if (k % TS >= detail::igrf_xV) t[k] = static_cast<S>(acc[k]);
    }
  }

  std::unique_ptr<S[]> terms_, rate_terms_;  // recursion factors and weights; rate weights
  std::unique_ptr<S[]> grad_;                // the gradient layout (detail::sh_fold_gradient)
  std::unique_ptr<S[]> rate_grad_;           // the same layout of the rate weights
  std::unique_ptr<wide[]> wide_grad_;        // its fold in the wide type when S is narrower
  std::unique_ptr<S[]> g_, h_;               // Schmidt coefficients at the year [T]
  std::unique_ptr<long double[]> schmidt_;   // s_nm, made once per allocation
  std::unique_ptr<wide[]> wide_acc_;         // the fold's accumulator when S is narrower
  int capacity_ = -1;                        // the storage's degree (the layout's)
  S a_ = S(0);
  double year_ = 0;
  int max_degree_ = 0;
  int rate_degree_ = 1;  // the highest degree with a nonzero rate (1 if none): the SV's sums
  igrf_status status_;
  char name_[64] = {};
};

template <class S>
using sh_model_result = result<sh_model<S>, igrf_status>;

/// The run-time model of `set` at decimal_year [year], truncated at max_degree (at most
/// sh_max_degree<S>): the rules of make_igrf_model (year span, degree range, warning band).
template <class S>
sh_model_result<S> make_sh_model(double decimal_year, int max_degree,
                                 const igrf_coefficient_set& set) noexcept {
  sh_model_result<S> out;
  out.error = out.value.rebuild(decimal_year, max_degree, set);
  return out;
}

/// The same at the set's full degree (capped at sh_max_degree<S>).
template <class S>
sh_model_result<S> make_sh_model(double decimal_year, const igrf_coefficient_set& set) noexcept {
  return make_sh_model<S>(decimal_year, std::min(set.max_degree, sh_max_degree<S>), set);
}

}  // namespace dipole
