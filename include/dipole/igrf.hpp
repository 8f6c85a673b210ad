#pragma once
// The International Geomagnetic Reference Field: coefficient sets versioned by name (igrf14),
// the time rule, and a model object that synthesises the field up to degree 13 anywhere outside
// the Earth's centre, poles included.
//
// Conventions (IGRF_NOTES.md, "The model"; Alken et al., Earth Planets Space 73, 49, 2021):
//   V = a sum_{n=1..N} (a/r)^{n+1} sum_{m=0..n} [g_n^m cos(m phi) + h_n^m sin(m phi)] P_n^m(cos th)
// with Schmidt semi-normalised P_n^m without the Condon-Shortley phase, a = 6371.2 km, geocentric
// spherical (r, th colatitude, phi east longitude), and B = -grad V. Earth-fixed frame E and local
// frame NED as in dipole/ned.hpp; the NED components are the X (north), Y (east), Z (down) of the
// IGRF literature.

#include <array>
#include <cmath>
#include <limits>

#include "dipole/geodetic.hpp"
#include "dipole/igrf14_coefficients.hpp"
#include "dipole/ned.hpp"
#include "dipole/scalar.hpp"

namespace dipole {

/// 1 nT in tesla. The library converts the table's nT to T in exactly one place,
/// igrf_gauss_coefficient_T(); everything downstream is in tesla.
inline constexpr long double tesla_per_nanotesla = 1e-9L;
/// 1 T in nT, for apps that print nT.
inline constexpr long double nanotesla_per_tesla = 1e9L;

/// A table of Gauss coefficients at equally spaced epochs, plus a secular variation (SV) after
/// the last epoch, with the validity rules that come with it. Sets are versioned by name
/// (STYLE.md point 5): a new IGRF generation is a new object, never a changed one.
struct igrf_coefficient_set {
  const char* name;              ///< e.g. "igrf14"
  int max_degree;                ///< highest degree n in the table
  int num_rows;                  ///< rows (g and h entries), in the order n = 1.., m = 0..n, g, h
  int num_epochs;                ///< model epochs; each row has num_epochs values, then the SV
  int first_epoch_year;          ///< first epoch [year]
  int epoch_step_years;          ///< spacing of the epochs [years]
  long double reference_radius_m;  ///< a [m]
  long double valid_until_year;    ///< last accepted decimal year (extrapolation with the SV)
  long double warn_after_year;     ///< decimal years after this get a warning flag
  const char* kind;                ///< 'g' or 'h', per row
  const unsigned char* degree;     ///< n, per row
  const unsigned char* order;      ///< m, per row
  const long double* values_nT;    ///< num_rows x (num_epochs + 1): values [nT], then SV [nT/yr]

  /// The last epoch [year], after which the SV applies.
  constexpr long double last_epoch_year() const noexcept {
    return static_cast<long double>(first_epoch_year) +
           static_cast<long double>(epoch_step_years) * static_cast<long double>(num_epochs - 1);
  }
};

/// IGRF-14 (IAGA V-MOD, doi:10.5281/zenodo.14012302): epochs 1900.0 ... 2025.0 every 5 years,
/// SV for 2025-2030 (degrees 1-8), degree 13 from 2000 (degrees 11-13 are zero before).
/// a = 6371.2 km. Valid 1900.0 to 2035.0, with a warning after 2030.0, as the official program
/// igrf14syn does (IGRF_NOTES.md, "Time").
inline constexpr igrf_coefficient_set igrf14 = {
    "igrf14",
    igrf_data::igrf14_max_degree,
    igrf_data::igrf14_num_rows,
    igrf_data::igrf14_num_epochs,
    igrf_data::igrf14_first_epoch_year,
    igrf_data::igrf14_epoch_step_years,
    6371200.0L,
    2035.0L,
    2030.0L,
    igrf_data::igrf14_kind,
    igrf_data::igrf14_degree,
    igrf_data::igrf14_order,
    igrf_data::igrf14_values_nT};

/// Why a model could not be built.
enum class igrf_problem : unsigned char {
  none,
  year_not_finite,     ///< the decimal year is NaN or infinite
  year_out_of_range,   ///< before the first epoch or after valid_until_year
  degree_out_of_range  ///< max_degree outside [1, set.max_degree]
};

/// What is allowed, as a sentence fragment.
constexpr const char* to_string(igrf_problem p) noexcept {
  switch (p) {
    case igrf_problem::none: return "ok";
    case igrf_problem::year_not_finite: return "the decimal year must be finite";
    case igrf_problem::year_out_of_range:
      return "the decimal year must be in [1900, 2035] for igrf14 (first epoch to valid_until)";
    case igrf_problem::degree_out_of_range: return "max_degree must be in [1, 13] for igrf14";
  }
  return "unknown";
}

/// The outcome of building a model: a failure, or success with perhaps a warning.
struct igrf_status {
  igrf_problem problem = igrf_problem::none;
  /// The year lies after warn_after_year (2030 for igrf14): the SV is extrapolated beyond the
  /// 5 years it was made for, and the model degrades (the official program warns too).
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
               decimal_year <= set.valid_until_year)) {
    st.problem = igrf_problem::year_out_of_range;
  } else if (max_degree < 1 || max_degree > set.max_degree) {
    st.problem = igrf_problem::degree_out_of_range;
  } else {
    st.extrapolation_warning = decimal_year > set.warn_after_year;
  }
  return st;
}

/// Where a decimal year falls in a set's time line (IGRF_NOTES.md, "Time"):
///   T_k <= t < T_k + step, T_k before the last epoch: g(t) = g_k + (t - T_k)/step (g_{k+1} - g_k)
///   t >= last epoch:                                   g(t) = g_last + SV (t - T_last)
/// The year must have passed check_igrf_request().
struct igrf_time_point {
  int column = 0;                  ///< k: the epoch column at or before t
  bool use_sv = false;             ///< t at or after the last epoch
  long double weight = 0.0L;       ///< (t - T_k)/step, in [0, 1), or t - T_last [years] with SV

  igrf_time_point(const igrf_coefficient_set& set, long double decimal_year) noexcept {
    const long double first = static_cast<long double>(set.first_epoch_year);
    const long double step = static_cast<long double>(set.epoch_step_years);
    const long double last = set.last_epoch_year();
    if (decimal_year >= last) {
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

  /// The coefficient of one row at this time [nT].
  long double value_nT(const igrf_coefficient_set& set, int row) const noexcept {
    const long double* v = set.values_nT + row * (set.num_epochs + 1);
    if (use_sv) return v[column] + v[set.num_epochs] * weight;
    return v[column] + weight * (v[column + 1] - v[column]);
  }
};

/// The Schmidt semi-normalised Gauss coefficient of one table row at a time point, in tesla.
/// This is the library's one nT -> T conversion.
template <class S>
S igrf_gauss_coefficient_T(const igrf_coefficient_set& set, const igrf_time_point& when,
                           int row) noexcept {
  return scalar_cast<S>(when.value_nT(set, row) * tesla_per_nanotesla);
}

namespace detail {

/// Index of (n, m), m <= n, in a triangular array: n (n + 1) / 2 + m.
constexpr int tri(int n, int m) noexcept { return n * (n + 1) / 2 + m; }

/// sqrt for positive x at compile time: Newton's iteration from above the root decreases
/// monotonically, so it stops at the first step that does not decrease.
constexpr long double constexpr_sqrt(long double x) noexcept {
  long double y = x > 1.0L ? x : 1.0L;
  for (int i = 0; i < 1000; ++i) {
    const long double next = 0.5L * (y + x / y);
    if (!(next < y)) break;
    y = next;
  }
  return y;
}

/// Highest degree the synthesis supports, and the size of its triangular arrays: the gradient
/// of degree n needs the V/W terms of degree n + 1.
inline constexpr int igrf_storage_degree = 13;
inline constexpr int igrf_num_coeffs = tri(igrf_storage_degree + 1, 0);      // n <= 13: 105
inline constexpr int igrf_num_vw = tri(igrf_storage_degree + 2, 0);          // n <= 14: 120

/// Constant factors of the synthesis, at compile time, per scalar type.
template <class S>
struct igrf_factors {
  /// Schmidt factor: P_n^m (Schmidt) = s_nm P_nm (unnormalised, no Condon-Shortley phase),
  /// s_n0 = 1, s_nm = sqrt(2 (n - m)! / (n + m)!) (IGRF_NOTES.md; Winch et al. 2005).
  static constexpr std::array<long double, igrf_num_coeffs> make_schmidt() noexcept {
    std::array<long double, igrf_num_coeffs> s{};
    for (int n = 0; n <= igrf_storage_degree; ++n) {
      s[static_cast<std::size_t>(tri(n, 0))] = 1.0L;
      for (int m = 1; m <= n; ++m) {
        long double ratio = 2.0L;  // 2 (n - m)! / (n + m)!
        for (int k = n - m + 1; k <= n + m; ++k) ratio /= static_cast<long double>(k);
        s[static_cast<std::size_t>(tri(n, m))] = constexpr_sqrt(ratio);
      }
    }
    return s;
  }
  /// Column recursion V_nm = k1 z~ V_{n-1,m} - k2 a~ V_{n-2,m} (Montenbruck & Gill, Satellite
  /// Orbits, 2000, section 3.2), with z~ = z a / r^2 and a~ = a^2 / r^2: k1 = (2n - 1)/(n - m), k2 = (n + m - 1)/(n - m), for n >= m + 2;
  /// k1 = 2m + 1 on the subdiagonal n = m + 1 (k2 unused there).
  static constexpr std::array<S, igrf_num_vw> make_k(bool second) noexcept {
    std::array<S, igrf_num_vw> k{};
    for (int n = 1; n <= igrf_storage_degree + 1; ++n) {
      for (int m = 0; m < n; ++m) {
        const long double num = second ? static_cast<long double>(n + m - 1)
                                       : static_cast<long double>(2 * n - 1);
        k[static_cast<std::size_t>(tri(n, m))] =
            scalar_cast<S>(num / static_cast<long double>(n - m));
      }
    }
    return k;
  }
  static constexpr std::array<long double, igrf_num_coeffs> schmidt = make_schmidt();
  static constexpr std::array<S, igrf_num_vw> k1 = make_k(false);
  static constexpr std::array<S, igrf_num_vw> k2 = make_k(true);
};

}  // namespace detail

/// The field at one point, in tesla, in two sets of components.
template <class S>
struct igrf_field {
  Vector3<S> B_NED;  ///< local north, east, down (X, Y, Z of the IGRF literature) [T]
  Vector3<S> B_E;    ///< Earth-fixed Cartesian components [T]
};

template <class S>
struct igrf_model_result;

/// The IGRF main field at one decimal year, truncated at max_degree, ready to evaluate.
///
/// Built by make_igrf_model() (or igrf_model::at()), which interpolates the coefficients to the
/// year once and folds the Schmidt and gradient factors into them; each evaluation then costs
/// one O(N^2) recursion, is noexcept and allocates nothing (fixed-size storage for degree 13).
///
/// Synthesis: the Cartesian V_nm/W_nm recursion of Montenbruck & Gill (Satellite Orbits, 2000,
/// section 3.2, the recursions for V_nm, W_nm and the acceleration), written there for gravity and applied to the magnetic
/// potential with GM/R -> a and unnormalised coefficients C = s_nm g, S = s_nm h. It never
/// divides by sin(colatitude), so the poles are ordinary points: B_E is exact there and B_NED is
/// the limit along the given meridian. Degree 1 alone is exactly the dipole
/// (a/r)^3 B0 [3 (m.r) r - m], m = (g11, h11, g10)/B0 (see dipole/epoch_dipole.hpp).
///
/// Accuracy: in double, the official check values (igrf14syn, printed to 1e-5 nT, accurate to
/// ~0.01 nT) are matched within 0.014 nT geocentric; GeographicLib's MagneticModel within
/// ~1e-9 nT (tests/test_igrf_geographiclib.cpp). Valid for r well above 0; at r = 0 the field
/// is infinite.
template <class S>
class igrf_model {
  static_assert(std::is_floating_point_v<S>,
                "dipole: igrf_model needs a floating-point scalar (float, double, long double)");

 public:
  using scalar = S;

  /// A model that failed to build: every field it returns is NaN. Use make_igrf_model().
  igrf_model() noexcept { clear(); }

  /// Builds the model of `set` at decimal_year, truncated at max_degree (1..set.max_degree).
  /// Never throws; check the status: on failure the model returns NaN fields.
  static igrf_model_result<S> at(const S& decimal_year, int max_degree = 13,
                                 const igrf_coefficient_set& set = igrf14) noexcept;

  /// The field [T] in Earth-fixed components at the Earth-fixed position r_E_m [m].
  Vector3<S> field_E(const Vector3<S>& r_E_m) const noexcept {
    return synthesise_E(r_E_m[0], r_E_m[1], r_E_m[2]);
  }

  /// The field [T] at geocentric radius radius_m [m], colatitude colat_rad [rad] and east
  /// longitude lon_rad [rad], in local north/east/down and in Earth-fixed components. At a pole
  /// (colatitude 0 or pi) NED is the limit along the meridian lon_rad.
  igrf_field<S> field(const S& radius_m, const S& colat_rad, const S& lon_rad) const noexcept {
    using std::cos;
    using std::sin;
    const S st = sin(colat_rad), ct = cos(colat_rad), sp = sin(lon_rad), cp = cos(lon_rad);
    igrf_field<S> f;
    f.B_E = synthesise_E(radius_m * st * cp, radius_m * st * sp, radius_m * ct);
    f.B_NED = dcm_NED_E_from_trig<S>(st, ct, sp, cp) * f.B_E;
    return f;
  }

  /// The field [T] in geocentric north/east/down components (see field()).
  Vector3<S> field_NED(const S& radius_m, const S& colat_rad, const S& lon_rad) const noexcept {
    return field(radius_m, colat_rad, lon_rad).B_NED;
  }

  /// The field [T] in the geodetic north/east/down frame (D along the WGS84 ellipsoid's inward
  /// normal) at the WGS84 geodetic position p (latitude and longitude [rad], height [m]).
  igrf_field<S> field_geodetic(const geodetic_position<S>& p) const noexcept {
    using std::cos;
    using std::sin;
    return field_geodetic_trig(sin(p.lat_rad), cos(p.lat_rad), sin(p.lon_rad), cos(p.lon_rad),
                               p.height_m);
  }

  /// As field_geodetic(), from sin and cos of the geodetic latitude and of the longitude. The
  /// geodetic NED frame is dcm_NED_E at the geodetic colatitude (sin th_gd = cos lat).
  igrf_field<S> field_geodetic_trig(const S& sin_lat, const S& cos_lat, const S& sin_lon,
                                    const S& cos_lon, const S& height_m) const noexcept {
    const geocentric_point<S> g =
        geocentric_from_geodetic_trig<S>(sin_lat, cos_lat, sin_lon, cos_lon, height_m);
    igrf_field<S> f;
    f.B_E = field_E(g.r_E_m);
    f.B_NED = dcm_NED_E_from_trig<S>(cos_lat, sin_lat, sin_lon, cos_lon) * f.B_E;
    return f;
  }

  /// The interpolated Schmidt semi-normalised coefficient g_n^m [T] (0 if (n, m) is outside
  /// the truncated model, NaN if the model failed to build).
  S g_T(int n, int m) const noexcept { return coefficient(g_, n, m); }
  /// The interpolated Schmidt semi-normalised coefficient h_n^m [T] (0 for m = 0).
  S h_T(int n, int m) const noexcept { return coefficient(h_, n, m); }

  /// The degree at which the model is truncated (0 if it failed to build).
  int max_degree() const noexcept { return max_degree_; }
  /// The decimal year the model was built for.
  const S& decimal_year() const noexcept { return year_; }
  /// The reference radius a [m].
  const S& reference_radius_m() const noexcept { return a_; }
  /// How the build went (a default-constructed model reports year_not_finite).
  const igrf_status& status() const noexcept { return status_; }
  /// The name of the coefficient set, e.g. "igrf14".
  const char* set_name() const noexcept { return set_name_; }

 private:
  using coeffs = std::array<S, detail::igrf_num_coeffs>;

  /// The constants of one V_n'm'/W_n'm' term of the synthesis (degree n' = n + 1 of the V/W
  /// recursion): its recursion factors and its weights in each field component.
  struct term {
    S k1, k2;    // column recursion factors (see igrf_factors)
    S xV, xW;    // Bx += xV V + xW W
    S yV, yW;    // By += yV V + yW W
    S zV, zW;    // Bz += zV V + zW W
  };
  /// Terms in column-major order (m' outer, n' = m'..14 inner); column m' starts here.
  static constexpr int column_start(int m) noexcept {
    return (detail::igrf_storage_degree + 2) * m - m * (m - 1) / 2;
  }

  void clear() noexcept {
    const S nan = std::numeric_limits<S>::quiet_NaN();
    g_.fill(nan);
    h_.fill(nan);
    for (term& t : terms_) t = {nan, nan, nan, nan, nan, nan, nan, nan};
    a_ = nan;
    year_ = nan;
    max_degree_ = 0;
    status_.problem = igrf_problem::year_not_finite;
  }

  S coefficient(const coeffs& c, int n, int m) const noexcept {
    if (!status_.ok()) return std::numeric_limits<S>::quiet_NaN();
    if (n < 1 || n > max_degree_ || m < 0 || m > n) return S(0);
    return c[static_cast<std::size_t>(detail::tri(n, m))];
  }

  void build(const igrf_coefficient_set& set, const igrf_time_point& when) noexcept {
    using detail::tri;
    using F = detail::igrf_factors<S>;
    // Interpolated and folded in long double, narrowed to S once.
    std::array<long double, detail::igrf_num_coeffs> g_wide{}, h_wide{};
    for (int row = 0; row < set.num_rows; ++row) {
      const int n = set.degree[row];
      const int m = set.order[row];
      if (n > max_degree_) continue;
      const auto i = static_cast<std::size_t>(tri(n, m));
      (set.kind[row] == 'g' ? g_wide : h_wide)[i] =
          igrf_gauss_coefficient_T<long double>(set, when, row);
    }
    for (std::size_t i = 0; i < g_.size(); ++i) {
      g_[i] = static_cast<S>(g_wide[i]);
      h_[i] = static_cast<S>(h_wide[i]);
    }
    // M&G's acceleration formula with GM/R^2 -> 1 and B = -grad V, for degree n and order m,
    // with the unnormalised C = s_nm g, S = s_nm h, V+- = V_{n+1,m+-1}, f = (n-m+2)(n-m+1):
    //   m = 0:  Bx += C V_{n+1,1},  By += C W_{n+1,1}
    //   m > 0:  Bx += C/2 V+ + S/2 W+ - f/2 (C V- + S W-),  By += C/2 W+ - S/2 V+ + f/2 (C W- - S V-)
    //   all m:  Bz += (n - m + 1) (C V_{n+1,m} + S W_{n+1,m})
    // Regrouped by the V/W term they multiply: V_n'm' (n' = n + 1) is V+ of order m' - 1,
    // V- of order m' + 1 and V0 of order m', so each term gets one weight per component.
    auto C = [&](int n, int m) { return F::schmidt[static_cast<std::size_t>(tri(n, m))] *
                                        g_wide[static_cast<std::size_t>(tri(n, m))]; };
    auto Sn = [&](int n, int m) { return F::schmidt[static_cast<std::size_t>(tri(n, m))] *
                                         h_wide[static_cast<std::size_t>(tri(n, m))]; };
    auto f = [](int n, int m) { return static_cast<long double>((n - m + 2) * (n - m + 1)); };
    for (int mp = 0; mp <= detail::igrf_storage_degree + 1; ++mp) {
      for (int np = mp; np <= detail::igrf_storage_degree + 1; ++np) {
        term& t = terms_[static_cast<std::size_t>(column_start(mp) + np - mp)];
        const auto iv = static_cast<std::size_t>(tri(np, mp));
        t.k1 = np > mp ? F::k1[iv] : S(0);
        t.k2 = np > mp + 1 ? F::k2[iv] : S(0);
        long double xV = 0, xW = 0, yV = 0, yW = 0, zV = 0, zW = 0;
        const int n = np - 1;
        if (n >= 1 && n <= max_degree_) {
          if (mp == 1) {  // V+ of order 0
            xV += C(n, 0);
            yW += C(n, 0);
          } else if (mp >= 2) {  // V+ of order mp - 1
            xV += 0.5L * C(n, mp - 1);
            xW += 0.5L * Sn(n, mp - 1);
            yV -= 0.5L * Sn(n, mp - 1);
            yW += 0.5L * C(n, mp - 1);
          }
          if (mp + 1 <= n) {  // V- of order mp + 1
            xV -= 0.5L * f(n, mp + 1) * C(n, mp + 1);
            xW -= 0.5L * f(n, mp + 1) * Sn(n, mp + 1);
            yV -= 0.5L * f(n, mp + 1) * Sn(n, mp + 1);
            yW += 0.5L * f(n, mp + 1) * C(n, mp + 1);
          }
          if (mp <= n) {  // V0 of order mp
            zV = static_cast<long double>(n - mp + 1) * C(n, mp);
            zW = static_cast<long double>(n - mp + 1) * Sn(n, mp);
          }
        }
        t.xV = static_cast<S>(xV);
        t.xW = static_cast<S>(xW);
        t.yV = static_cast<S>(yV);
        t.yW = static_cast<S>(yW);
        t.zV = static_cast<S>(zV);
        t.zW = static_cast<S>(zW);
      }
    }
  }

  /// B [T] in E components at (x, y, z) [m]: the V/W recursions of M&G section 3.2, with the
  /// weighted sum taken as each term is made, so no V/W array is stored.
  ///   V_00 = a/r, W_00 = 0
  ///   V_mm = (2m - 1)(x~ V_{m-1,m-1} - y~ W_{m-1,m-1}),  W_mm = (2m - 1)(x~ W_{m-1,m-1} + y~ V_{m-1,m-1})
  ///   V_nm = k1 z~ V_{n-1,m} - k2 a~ V_{n-2,m}   (V_{m-1,m} = 0), the same for W
  /// with (x~, y~, z~) = (x, y, z) a / r^2 and a~ = a^2 / r^2.
  Vector3<S> synthesise_E(const S& x, const S& y, const S& z) const noexcept {
    using std::sqrt;
    const int top = max_degree_ + 1;  // the gradient of degree n uses degree n + 1
    const S inv_r2 = S(1) / (x * x + y * y + z * z);
    const S a_r2 = a_ * inv_r2;  // a / r^2
    const S xa = x * a_r2, ya = y * a_r2, za = z * a_r2, aa = a_ * a_r2;
    // Six accumulators, so the sums do not wait on each other.
    S bxV = S(0), bxW = S(0), byV = S(0), byW = S(0), bzV = S(0), bzW = S(0);
    // Column 0: W_n0 = 0.
    {
      const term* t = terms_.data();
      S V2 = sqrt(aa);  // V_00 = a / r
      S V1 = t[1].k1 * za * V2;
      for (int n = 2; n <= top; ++n) {
        const term& tn = t[n];
        const S V = tn.k1 * za * V1 - tn.k2 * aa * V2;
        bxV += tn.xV * V;
        byV += tn.yV * V;
        bzV += tn.zV * V;
        V2 = V1;
        V1 = V;
      }
    }
    S Vd = sqrt(aa), Wd = S(0);  // the diagonal V_mm, W_mm
    for (int m = 1; m <= top; ++m) {
      const S fd = static_cast<S>(2 * m - 1);
      const S Vn = fd * (xa * Vd - ya * Wd);
      Wd = fd * (xa * Wd + ya * Vd);
      Vd = Vn;
      const term* t = terms_.data() + column_start(m);
      bxV += t[0].xV * Vd;
      bxW += t[0].xW * Wd;
      byV += t[0].yV * Vd;
      byW += t[0].yW * Wd;
      bzV += t[0].zV * Vd;
      bzW += t[0].zW * Wd;
      if (m == top) break;
      S V2 = Vd, W2 = Wd;
      S V1 = t[1].k1 * za * Vd, W1 = t[1].k1 * za * Wd;
      bxV += t[1].xV * V1;
      bxW += t[1].xW * W1;
      byV += t[1].yV * V1;
      byW += t[1].yW * W1;
      bzV += t[1].zV * V1;
      bzW += t[1].zW * W1;
      for (int j = 2; j <= top - m; ++j) {
        const term& tn = t[j];
        const S f1 = tn.k1 * za, f2 = tn.k2 * aa;
        const S V = f1 * V1 - f2 * V2;
        const S W = f1 * W1 - f2 * W2;
        bxV += tn.xV * V;
        bxW += tn.xW * W;
        byV += tn.yV * V;
        byW += tn.yW * W;
        bzV += tn.zV * V;
        bzW += tn.zW * W;
        V2 = V1;
        V1 = V;
        W2 = W1;
        W1 = W;
      }
    }
    return Vector3<S>(bxV + bxW, byV + byW, bzV + bzW);
  }

  coeffs g_, h_;  // Schmidt semi-normalised coefficients at the year [T]
  std::array<term, detail::igrf_num_vw> terms_;
  S a_;
  S year_;
  int max_degree_;
  igrf_status status_;
  const char* set_name_ = "";

  template <class T>
  friend igrf_model_result<T> make_igrf_model(const T&, int, const igrf_coefficient_set&) noexcept;
};

/// A model and how its build went. On failure (status.ok() false) the model returns NaN.
template <class S>
struct igrf_model_result {
  igrf_model<S> model;
  igrf_status status;

  bool ok() const noexcept { return status.ok(); }
};

/// The model of `set` (default igrf14) at decimal_year [year], truncated at max_degree.
/// Fails (status.problem) for a non-finite year, a year outside [first epoch, valid_until]
/// ([1900, 2035] for igrf14) or a degree outside [1, set.max_degree]; warns
/// (status.extrapolation_warning) for years after warn_after_year (2030).
template <class S>
igrf_model_result<S> make_igrf_model(const S& decimal_year, int max_degree = 13,
                                     const igrf_coefficient_set& set = igrf14) noexcept {
  static_assert(std::is_floating_point_v<S>, "dipole: make_igrf_model needs a floating-point S");
  igrf_model_result<S> out;
  out.status = check_igrf_request(static_cast<long double>(decimal_year), max_degree, set);
  if (!out.status.ok() || set.max_degree > detail::igrf_storage_degree) {
    if (out.status.ok()) out.status.problem = igrf_problem::degree_out_of_range;
    out.model.status_ = out.status;
    return out;
  }
  igrf_model<S>& m = out.model;
  m.status_ = out.status;
  m.max_degree_ = max_degree;
  m.year_ = decimal_year;
  m.a_ = scalar_cast<S>(set.reference_radius_m);
  m.set_name_ = set.name;
  m.build(set, igrf_time_point(set, static_cast<long double>(decimal_year)));
  return out;
}

template <class S>
igrf_model_result<S> igrf_model<S>::at(const S& decimal_year, int max_degree,
                                       const igrf_coefficient_set& set) noexcept {
  return make_igrf_model<S>(decimal_year, max_degree, set);
}

}  // namespace dipole
