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
#include <type_traits>

#include "dipole/constants.hpp"
#include "dipole/geodetic.hpp"
#include "dipole/igrf14_coefficients.hpp"
#include "dipole/ned.hpp"
#include "dipole/scalar.hpp"

namespace dipole {

/// A table of Gauss coefficients at equally spaced epochs, plus a secular variation (SV) after
/// the last epoch, with the validity rules that come with it. Sets are versioned by name
/// (STYLE.md point 5): a new IGRF generation is a new object, never a changed one.
struct igrf_coefficient_set {
  const char* name;                ///< e.g. "igrf14"
  int max_degree;                  ///< highest degree n in the table
  int num_rows;                    ///< rows (g and h entries), in the order n = 1.., m = 0..n, g, h
  int num_epochs;                  ///< model epochs; each row has num_epochs values, then the SV
  int first_epoch_year;            ///< first epoch [year]
  int epoch_step_years;            ///< spacing of the epochs [years]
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
inline constexpr igrf_coefficient_set igrf14 = {"igrf14",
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
  int column = 0;             ///< k: the epoch column at or before t
  bool use_sv = false;        ///< t at or after the last epoch
  long double weight = 0.0L;  ///< (t - T_k)/step, in [0, 1), or t - T_last [years] with SV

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

  /// The coefficient of one row at this time [T], evaluated in W.
  template <class W>
  W value_T(const igrf_coefficient_set& set, int row) const noexcept;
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

/// The Schmidt semi-normalised Gauss coefficient of one table row at a time point [T],
/// evaluated in S.
template <class S>
S igrf_gauss_coefficient_T(const igrf_coefficient_set& set, const igrf_time_point& when,
                           int row) noexcept {
  return when.value_T<S>(set, row);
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
inline constexpr int igrf_num_coeffs = tri(igrf_storage_degree + 1, 0);  // n <= 13: 105
inline constexpr int igrf_num_vw = tri(igrf_storage_degree + 2, 0);      // n <= 14: 120

/// Layout of the synthesis terms: one term per V_n'm'/W_n'm' (n' = 0..14, m' = 0..n'), in
/// column-major order (m' outer, n' inner), each term igrf_term_size numbers: the column
/// recursion factors k1, k2, then the weights of V and W in Bx, By, Bz.
inline constexpr int igrf_term_size = 8;
inline constexpr int igrf_k1 = 0, igrf_k2 = 1, igrf_xV = 2, igrf_xW = 3, igrf_yV = 4, igrf_yW = 5,
                     igrf_zV = 6, igrf_zW = 7;
/// Index of the first term of column m'.
constexpr int igrf_column_start(int m) noexcept {
  return (igrf_storage_degree + 2) * m - m * (m - 1) / 2;
}
/// Index of the term (n', m').
constexpr int igrf_term(int n, int m) noexcept { return igrf_column_start(m) + n - m; }

/// Constant factors of the synthesis, made at compile time for each scalar type.
template <class S>
struct igrf_factors {
  /// The type a model is built in: double for float and double models (a float model is then
  /// rounded once), long double for a long double model.
  using wide = std::conditional_t<(sizeof(S) > sizeof(double)), S, double>;

  /// Schmidt factor: P_n^m (Schmidt) = s_nm P_nm (unnormalised, no Condon-Shortley phase),
  /// s_n0 = 1, s_nm = sqrt(2 (n - m)! / (n + m)!) (IGRF_NOTES.md; Winch et al. 2005).
  static constexpr long double schmidt(int n, int m) noexcept {
    if (m == 0) return 1.0L;
    long double ratio = 2.0L;  // 2 (n - m)! / (n + m)!
    for (int k = n - m + 1; k <= n + m; ++k) ratio /= static_cast<long double>(k);
    return constexpr_sqrt(ratio);
  }

  /// Every term with its recursion factors and zero weights. Column recursion
  /// V_nm = k1 z~ V_{n-1,m} - k2 a~ V_{n-2,m} (Montenbruck & Gill, Satellite Orbits, 2000,
  /// section 3.2; z~ = z a / r^2, a~ = a^2 / r^2): k1 = (2n - 1)/(n - m), k2 = (n + m - 1)/(n - m);
  /// on the subdiagonal n = m + 1 only k1 = 2m + 1 is used (V_{m-1,m} = 0); none on the diagonal.
  static constexpr std::array<S, igrf_term_size * igrf_num_vw> make_prototype() noexcept {
    std::array<S, igrf_term_size * igrf_num_vw> t{};
    for (int m = 0; m <= igrf_storage_degree + 1; ++m) {
      for (int n = m + 1; n <= igrf_storage_degree + 1; ++n) {
        const int at = igrf_term_size * igrf_term(n, m);
        const auto i = static_cast<std::size_t>(at);
        const long double d = static_cast<long double>(n - m);
        t[i + igrf_k1] = scalar_cast<S>(static_cast<long double>(2 * n - 1) / d);
        t[i + igrf_k2] = scalar_cast<S>(static_cast<long double>(n + m - 1) / d);
      }
    }
    return t;
  }

  /// Where one Gauss coefficient goes: M&G's acceleration formula with GM/R^2 -> 1 and
  /// B = -grad V, for degree n and order m, C = s_nm g, S = s_nm h, V+- = V_{n+1,m+-1},
  /// f = (n - m + 2)(n - m + 1):
  ///   m = 0:  Bx += C V_{n+1,1},  By += C W_{n+1,1}
  ///   m > 0:  Bx += C/2 V+ + S/2 W+ - f/2 (C V- + S W-),
  ///           By += C/2 W+ - S/2 V+ + f/2 (C W- - S V-)
  ///   all m:  Bz += (n - m + 1) (C V_{n+1,m} + S W_{n+1,m})
  /// so g_nm (or h_nm) adds `factor * value` to at most 5 weights, at `slot` (flat indices).
  /// Unused entries have factor 0 (and add 0 to a real slot), so the build loop has no branch.
  struct scatter {
    int count = 0;
    int slot[5] = {igrf_xV, igrf_xV, igrf_xV, igrf_xV, igrf_xV};
    wide factor[5] = {0, 0, 0, 0, 0};

    constexpr void add(int term, int weight, long double f) noexcept {
      slot[count] = igrf_term_size * term + weight;
      factor[count] = static_cast<wide>(f);
      ++count;
    }
  };
  static constexpr std::array<scatter, 2 * igrf_num_coeffs> make_scatter() noexcept {
    std::array<scatter, 2 * igrf_num_coeffs> sc{};
    for (int n = 1; n <= igrf_storage_degree; ++n) {
      for (int m = 0; m <= n; ++m) {
        const long double s = schmidt(n, m);
        const long double half_f = 0.5L * static_cast<long double>((n - m + 2) * (n - m + 1));
        const long double dz = static_cast<long double>(n - m + 1);
        const int ig = 2 * tri(n, m), ih = ig + 1;
        scatter& g = sc[static_cast<std::size_t>(ig)];
        scatter& h = sc[static_cast<std::size_t>(ih)];
        if (m == 0) {
          g.add(igrf_term(n + 1, 1), igrf_xV, s);
          g.add(igrf_term(n + 1, 1), igrf_yW, s);
          g.add(igrf_term(n + 1, 0), igrf_zV, dz * s);
          continue;  // h_n0 does not exist
        }
        g.add(igrf_term(n + 1, m + 1), igrf_xV, 0.5L * s);
        g.add(igrf_term(n + 1, m + 1), igrf_yW, 0.5L * s);
        g.add(igrf_term(n + 1, m - 1), igrf_xV, -half_f * s);
        g.add(igrf_term(n + 1, m - 1), igrf_yW, half_f * s);
        g.add(igrf_term(n + 1, m), igrf_zV, dz * s);
        h.add(igrf_term(n + 1, m + 1), igrf_xW, 0.5L * s);
        h.add(igrf_term(n + 1, m + 1), igrf_yV, -0.5L * s);
        h.add(igrf_term(n + 1, m - 1), igrf_xW, -half_f * s);
        h.add(igrf_term(n + 1, m - 1), igrf_yV, -half_f * s);
        h.add(igrf_term(n + 1, m), igrf_zW, dz * s);
      }
    }
    return sc;
  }

  static constexpr std::array<S, igrf_term_size* igrf_num_vw> prototype = make_prototype();
  /// scatter_of[2 tri(n, m)] for g_nm, [2 tri(n, m) + 1] for h_nm.
  static constexpr std::array<scatter, 2 * igrf_num_coeffs> scatter_of = make_scatter();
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
template <class S, int Columns = igrf_data::igrf14_num_epochs + 1>
class igrf_series;

/// The IGRF main field at one decimal year, truncated at max_degree, ready to evaluate.
///
/// Built by make_igrf_model() (or igrf_model::at(), or rebuilt in place by rebuild()), which
/// interpolates the coefficients to the year once and folds the Schmidt and gradient factors
/// into them; each evaluation then costs one O(N^2) recursion, is noexcept and allocates
/// nothing (fixed-size storage for degree 13).
///
/// Synthesis: the Cartesian V_nm/W_nm recursion of Montenbruck & Gill (Satellite Orbits, 2000,
/// section 3.2, the recursions for V_nm, W_nm and the acceleration), written there for gravity
/// and applied to the magnetic potential with GM/R -> a and unnormalised coefficients
/// C = s_nm g, S = s_nm h. It never
/// divides by sin(colatitude), so the poles are ordinary points: B_E is exact there and B_NED is
/// the limit along the given meridian. Degree 1 alone is exactly the dipole
/// (a/r)^3 B0 [3 (m.r) r - m], m = (g11, h11, g10)/B0 (see dipole/epoch_dipole.hpp).
///
/// Accuracy (tests/test_igrf_official.cpp, test_igrf_geographiclib.cpp): in double the official
/// check values (igrf14syn output, good to ~0.01 nT) are matched within 0.014 nT geocentric and
/// 0.08 nT geodetic, GeographicLib's MagneticModel within 1.0e-10 nT (2.5e-15 relative) at
/// 24000 random points. Rounding is below 32 eps |B| in float and double (13.8 eps_float seen,
/// i.e. < 0.07 nT at the surface in float). Valid for any r > 0 (the potential's own domain
/// is outside the sources); at r = 0 the field is infinite.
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

  /// Rebuilds this model in place for `set` at decimal_year, truncated at max_degree, and
  /// returns how it went (the same rules as make_igrf_model). Cheaper than building a new model
  /// when the year changes often (e.g. one per input line); on failure the model returns NaN.
  igrf_status rebuild(const S& decimal_year, int max_degree = 13,
                      const igrf_coefficient_set& set = igrf14) noexcept {
    igrf_status st = check_igrf_request(static_cast<long double>(decimal_year), max_degree, set);
    if (st.ok() && set.max_degree > detail::igrf_storage_degree)
      st.problem = igrf_problem::degree_out_of_range;
    if (!st.ok()) {
      clear();
      status_ = st;
      return st;
    }
    status_ = st;
    max_degree_ = max_degree;
    year_ = decimal_year;
    a_ = scalar_cast<S>(set.reference_radius_m);
    set_name_ = set.name;
    using W = typename detail::igrf_factors<S>::wide;
    const igrf_time_point when(set, static_cast<long double>(decimal_year));
    fold(set, true, [&](int row) { return when.value_T<W>(set, row); });
    return st;
  }

 private:
  using coeffs = std::array<S, detail::igrf_num_coeffs>;
  using terms = std::array<S, detail::igrf_term_size * detail::igrf_num_vw>;

  void clear() noexcept {
    const S nan = std::numeric_limits<S>::quiet_NaN();
    g_.fill(nan);
    h_.fill(nan);
    terms_.fill(nan);
    a_ = nan;
    year_ = nan;
    max_degree_ = 0;
    status_.problem = igrf_problem::year_not_finite;
    set_name_ = "";
  }

  S coefficient(const coeffs& c, int n, int m) const noexcept {
    if (!status_.ok()) return std::numeric_limits<S>::quiet_NaN();
    if (n < 1 || n > max_degree_ || m < 0 || m > n) return S(0);
    return c[static_cast<std::size_t>(detail::tri(n, m))];
  }

  /// Sets g_, h_ and terms_ from the coefficients value_T(row) [T] (evaluated in the wide type
  /// W): each coefficient, times its constant factors, is added to the weights of the terms it
  /// multiplies (igrf_factors::scatter). Without recursion factors (k1 = k2 = 0) the terms are a
  /// pure rate, for igrf_series's SV column.
  template <class Value>
  void fold(const igrf_coefficient_set& set, bool recursion_factors, Value&& value_T) noexcept {
    using F = detail::igrf_factors<S>;
    using W = typename F::wide;
    g_.fill(S(0));
    h_.fill(S(0));
    if (recursion_factors) {
      terms_ = F::prototype;
    } else {
      terms_.fill(S(0));
    }
    // The weights are sums of up to two products: accumulate in W, round to S once.
    [[maybe_unused]] std::array<
        W, std::is_same_v<S, W> ? 1 : detail::igrf_term_size * detail::igrf_num_vw>
        wide_acc{};
    for (int row = 0; row < set.num_rows; ++row) {
      const int n = set.degree[row];
      if (n > max_degree_) continue;
      const int i = detail::tri(n, set.order[row]);
      const bool is_g = set.kind[row] == 'g';
      const W v = value_T(row);
      (is_g ? g_ : h_)[static_cast<std::size_t>(i)] = static_cast<S>(v);
      const int which = 2 * i + (is_g ? 0 : 1);
      const auto& sc = F::scatter_of[static_cast<std::size_t>(which)];
      auto& acc = [&]() -> auto& {
        if constexpr (std::is_same_v<S, W>) {
          return terms_;
        } else {
          return wide_acc;
        }
      }
      ();
      for (int e = 0; e < 5; ++e)  // all 5: a fixed trip count the compiler unrolls
        acc[static_cast<std::size_t>(sc.slot[e])] += sc.factor[e] * v;
    }
    if constexpr (!std::is_same_v<S, W>) {
      for (std::size_t k = 0; k < terms_.size(); ++k)
        if (k % detail::igrf_term_size >= detail::igrf_xV) terms_[k] = static_cast<S>(wide_acc[k]);
    }
  }

  /// B [T] in E components at (x, y, z) [m]: the V/W recursions of M&G section 3.2, with the
  /// weighted sum taken as each term is made, so no V/W array is stored.
  ///   V_00 = a/r, W_00 = 0
  ///   V_mm = (2m - 1)(x~ V_{m-1,m-1} - y~ W_{m-1,m-1}),
  ///   W_mm = (2m - 1)(x~ W_{m-1,m-1} + y~ V_{m-1,m-1})
  ///   V_nm = k1 z~ V_{n-1,m} - k2 a~ V_{n-2,m}   (V_{m-1,m} = 0), the same for W
  /// with (x~, y~, z~) = (x, y, z) a / r^2 and a~ = a^2 / r^2.
  Vector3<S> synthesise_E(const S& x, const S& y, const S& z) const noexcept {
    using std::sqrt;
    namespace d = detail;
    constexpr int T = d::igrf_term_size;
    const int top = max_degree_ + 1;  // the gradient of degree n uses degree n + 1
    const S inv_r2 = S(1) / (x * x + y * y + z * z);
    const S a_r2 = a_ * inv_r2;  // a / r^2
    const S xa = x * a_r2, ya = y * a_r2, za = z * a_r2, aa = a_ * a_r2;
    // Six accumulators, so the sums do not wait on each other.
    S bxV = S(0), bxW = S(0), byV = S(0), byW = S(0), bzV = S(0), bzW = S(0);
    {  // Column 0: W_n0 = 0. V_00 and V_10 carry no weight (there is no degree 0).
      const S* t = terms_.data();
      S V2 = sqrt(aa);                     // V_00 = a / r
      S V1 = t[T + d::igrf_k1] * za * V2;  // V_10
      for (int n = 2; n <= top; ++n) {
        const S* tn = t + T * n;
        const S V = tn[d::igrf_k1] * za * V1 - tn[d::igrf_k2] * aa * V2;
        bxV += tn[d::igrf_xV] * V;
        byV += tn[d::igrf_yV] * V;
        bzV += tn[d::igrf_zV] * V;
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
      const S* t = terms_.data() + T * d::igrf_column_start(m);
      bxV += t[d::igrf_xV] * Vd;
      bxW += t[d::igrf_xW] * Wd;
      byV += t[d::igrf_yV] * Vd;
      byW += t[d::igrf_yW] * Wd;
      bzV += t[d::igrf_zV] * Vd;
      bzW += t[d::igrf_zW] * Wd;
      if (m == top) break;
      const S* t1 = t + T;
      S V2 = Vd, W2 = Wd;
      S V1 = t1[d::igrf_k1] * za * Vd, W1 = t1[d::igrf_k1] * za * Wd;
      bxV += t1[d::igrf_xV] * V1;
      bxW += t1[d::igrf_xW] * W1;
      byV += t1[d::igrf_yV] * V1;
      byW += t1[d::igrf_yW] * W1;
      bzV += t1[d::igrf_zV] * V1;
      bzW += t1[d::igrf_zW] * W1;
      for (int j = 2; j <= top - m; ++j) {
        const S* tn = t + T * j;
        const S f1 = tn[d::igrf_k1] * za, f2 = tn[d::igrf_k2] * aa;
        const S V = f1 * V1 - f2 * V2;
        const S W = f1 * W1 - f2 * W2;
        bxV += tn[d::igrf_xV] * V;
        bxW += tn[d::igrf_xW] * W;
        byV += tn[d::igrf_yV] * V;
        byW += tn[d::igrf_yW] * W;
        bzV += tn[d::igrf_zV] * V;
        bzW += tn[d::igrf_zW] * W;
        V2 = V1;
        V1 = V;
        W2 = W1;
        W1 = W;
      }
    }
    return Vector3<S>(bxV + bxW, byV + byW, bzV + bzW);
  }

  coeffs g_, h_;  // Schmidt semi-normalised coefficients at the year [T]
  terms terms_;   // recursion factors and folded weights, see igrf_factors
  S a_;
  S year_;
  int max_degree_;
  igrf_status status_;
  const char* set_name_ = "";

  template <class T, int C>
  friend class igrf_series;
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
  out.status = out.model.rebuild(decimal_year, max_degree, set);
  return out;
}

template <class S>
igrf_model_result<S> igrf_model<S>::at(const S& decimal_year, int max_degree,
                                       const igrf_coefficient_set& set) noexcept {
  return make_igrf_model<S>(decimal_year, max_degree, set);
}

/// Every epoch of a coefficient set folded once, so that a model for any decimal year costs one
/// linear interpolation of the folded weights (about 1000 multiply-adds, which vectorise)
/// instead of the fold of every coefficient that rebuild() does: the tool for inputs whose
/// year changes from one point to the next (dipole-field, GeographicLib's per-call time rule).
///
/// The fold is linear in the coefficients and the coefficients are linear in time between
/// epochs, so interpolating the folded weights gives the same model as folding the
/// interpolated coefficients, to rounding (tests/test_igrf_series.cpp). Fixed-size storage:
/// Columns (epochs + 1 for the SV) x ~1170 numbers, 250 KB for double; build it once, and not
/// on a small stack. Columns must be at least set.num_epochs + 1.
template <class S, int Columns>
class igrf_series {
  static_assert(std::is_floating_point_v<S>, "dipole: igrf_series needs a floating-point S");

 public:
  /// Folds every epoch and the SV of `set`, truncated at max_degree. Check status(): it fails
  /// for a degree outside [1, set.max_degree] or a set with more than Columns - 1 epochs.
  explicit igrf_series(int max_degree = 13, const igrf_coefficient_set& set = igrf14) noexcept
      : set_(&set), max_degree_(max_degree) {
    status_ = check_igrf_request(static_cast<long double>(set.first_epoch_year), max_degree, set);
    if (status_.ok() &&
        (set.num_epochs + 1 > Columns || set.max_degree > detail::igrf_storage_degree))
      status_.problem = igrf_problem::degree_out_of_range;
    if (!status_.ok()) return;
    using W = typename detail::igrf_factors<S>::wide;
    igrf_model<S> scratch;
    scratch.max_degree_ = max_degree;
    for (int c = 0; c <= set.num_epochs; ++c) {
      // Column num_epochs is the SV: a pure rate, with no recursion factors.
      scratch.fold(set, c < set.num_epochs, [&](int row) { return igrf_table_T<W>(set, row, c); });
      column& col = columns_[static_cast<std::size_t>(c)];
      col.g = scratch.g_;
      col.h = scratch.h_;
      col.terms = scratch.terms_;
    }
  }

  /// Sets `out` to the model at decimal_year (the rules of make_igrf_model) and returns how it
  /// went; on failure `out` returns NaN.
  igrf_status model_at(const S& decimal_year, igrf_model<S>& out) const noexcept {
    igrf_status st = status_;
    if (st.ok())
      st = check_igrf_request(static_cast<long double>(decimal_year), max_degree_, *set_);
    if (!st.ok()) {
      out.clear();
      out.status_ = st;
      return st;
    }
    const igrf_time_point when(*set_, static_cast<long double>(decimal_year));
    const S w = static_cast<S>(when.weight);
    const column& a = columns_[static_cast<std::size_t>(when.column)];
    if (when.use_sv) {  // g(t) = g_last + SV (t - T_last), folded
      const column& sv = columns_[static_cast<std::size_t>(set_->num_epochs)];
      lerp_rate(a.terms, sv.terms, w, out.terms_);
      lerp_rate(a.g, sv.g, w, out.g_);
      lerp_rate(a.h, sv.h, w, out.h_);
    } else {  // g(t) = g_k + w (g_{k+1} - g_k), folded
      const int next = when.column + 1;
      const column& b = columns_[static_cast<std::size_t>(next)];
      lerp(a.terms, b.terms, w, out.terms_);
      lerp(a.g, b.g, w, out.g_);
      lerp(a.h, b.h, w, out.h_);
    }
    out.status_ = st;
    out.max_degree_ = max_degree_;
    out.year_ = decimal_year;
    out.a_ = scalar_cast<S>(set_->reference_radius_m);
    out.set_name_ = set_->name;
    return st;
  }

  /// How the fold went.
  const igrf_status& status() const noexcept { return status_; }
  /// The degree every model of this series is truncated at.
  int max_degree() const noexcept { return max_degree_; }

 private:
  struct column {
    std::array<S, detail::igrf_num_coeffs> g, h;
    std::array<S, detail::igrf_term_size * detail::igrf_num_vw> terms;
  };

  template <std::size_t N>
  static void lerp(const std::array<S, N>& a, const std::array<S, N>& b, const S& w,
                   std::array<S, N>& out) noexcept {
    for (std::size_t k = 0; k < N; ++k) out[k] = a[k] + w * (b[k] - a[k]);
  }
  template <std::size_t N>
  static void lerp_rate(const std::array<S, N>& a, const std::array<S, N>& rate, const S& dt,
                        std::array<S, N>& out) noexcept {
    for (std::size_t k = 0; k < N; ++k) out[k] = a[k] + rate[k] * dt;
  }

  const igrf_coefficient_set* set_;
  int max_degree_;
  igrf_status status_;
  std::array<column, static_cast<std::size_t>(Columns)> columns_{};
};

}  // namespace dipole
