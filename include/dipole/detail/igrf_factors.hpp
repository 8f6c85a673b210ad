#pragma once
// The constant factors of the spherical-harmonic synthesis (dipole/igrf_model.hpp): the layout
// of its triangular arrays, the Schmidt factors, the recursion factors and where each Gauss
// coefficient goes, all made at compile time. An implementation detail: not a public API.

#include <array>
#include <type_traits>

#include "dipole/scalar.hpp"

namespace dipole {

namespace detail {

/// Index of (n, m), m <= n, in a triangular array: n (n + 1) / 2 + m.
constexpr int tri(int n, int m) noexcept { return n * (n + 1) / 2 + m; }

/// sqrt for positive x at compile time: Newton's iteration from above the root decreases
/// monotonically, so it stops at the first step that does not decrease.
constexpr long double constexpr_sqrt(long double x) noexcept {
  long double y = x > 1.0L ? x : 1.0L;
  for (int i = 0; i < 4000; ++i) {  // from 1 down to sqrt(2/280!) ~ 1e-281 takes ~940 halvings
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
/// Index of the first term of column m' in the layout of a model of storage degree D (terms to
/// n' = D + 1): the compiled-in sets use D = igrf_storage_degree, a run-time model
/// (dipole/sh_model.hpp) its own degree. The synthesis' arithmetic does not depend on D.
constexpr int sh_column_start(int m, int storage_degree) noexcept {
  return (storage_degree + 2) * m - m * (m - 1) / 2;
}
/// Index of the term (n', m') in the layout of storage degree D.
constexpr int sh_term(int n, int m, int storage_degree) noexcept {
  return sh_column_start(m, storage_degree) + n - m;
}
/// Number of terms (n' = 0..D + 1) in the layout of storage degree D.
constexpr int sh_num_terms(int storage_degree) noexcept { return tri(storage_degree + 2, 0); }
/// Index of the first term of column m' (compiled-in layout).
constexpr int igrf_column_start(int m) noexcept { return sh_column_start(m, igrf_storage_degree); }
/// Index of the term (n', m') (compiled-in layout).
constexpr int igrf_term(int n, int m) noexcept { return igrf_column_start(m) + n - m; }

/// Layout of the field-and-gradient terms (igrf_model::field_and_gradient_E): the gradient of
/// degree n uses V/W of degree n + 2, so one term per V_n''m''/W_n''m'' with n'' = 0..15, column-
/// major like the field's, each term igrf_grad_term_size numbers: k1, k2, then for each of 8
/// outputs (Bx, By, Bz, then G_xx, G_xy, G_xz, G_yy, G_yz, G_ik = dB_i/dx_k: the independent
/// entries of a symmetric, trace-free G) the weight of V (at igrf_grad_V + k) and of W (at
/// igrf_grad_W + k): the 8 V weights, then the 8 W weights, contiguous so that the 8 sums
/// vectorise.
inline constexpr int igrf_grad_degree = igrf_storage_degree + 2;
inline constexpr int igrf_grad_num_terms = tri(igrf_grad_degree + 1, 0);  // n'' <= 15: 136
inline constexpr int igrf_grad_outputs = 8;
/// The output slot of G_ik (i <= k, not G_zz), counted from the first G slot (3); -1 for the
/// entries the layout does not store (G_yx, G_zx, G_zy: the symmetric ones; G_zz = -G_xx - G_yy).
constexpr int igrf_grad_slot(int i, int k) noexcept {
  constexpr int slot[3][3] = {{3, 4, 5}, {-1, 6, 7}, {-1, -1, -1}};
  return slot[i][k];
}
inline constexpr int igrf_grad_weight = 2;
inline constexpr int igrf_grad_term_size = igrf_grad_weight + 2 * igrf_grad_outputs;
inline constexpr int igrf_grad_V = igrf_grad_weight;
inline constexpr int igrf_grad_W = igrf_grad_weight + igrf_grad_outputs;
/// Index of the first term of column m'' in the gradient layout.
constexpr int igrf_grad_column_start(int m) noexcept {
  return (igrf_grad_degree + 1) * m - m * (m - 1) / 2;
}
/// Index of the term (n'', m'') in the gradient layout.
constexpr int igrf_grad_term(int n, int m) noexcept { return igrf_grad_column_start(m) + n - m; }

/// Constant factors of the synthesis, made at compile time for each scalar type.
template <class S>
struct igrf_factors {
  /// The type a model is built in: double for float and double models (a float model is then
  /// rounded once), long double for a long double model.
  using wide = std::conditional_t<(sizeof(S) > sizeof(double)), S, double>;

  /// Schmidt factor: P_n^m (Schmidt) = s_nm P_nm (unnormalised, no Condon-Shortley phase),
  /// s_n0 = 1, s_nm = sqrt(2 (n - m)! / (n + m)!) (docs/igrf-notes.md; Winch et al. 2005).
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
    set_recursion_factors(t.data(), igrf_storage_degree);
    return t;
  }

  /// Writes the recursion factors k1, k2 of every term of the layout of storage degree D into
  /// t (sh_num_terms(D) terms; the weights are left alone): the compiled-in prototype and a
  /// run-time model's terms, by the same arithmetic.
  static constexpr void set_recursion_factors(S* t, int storage_degree) noexcept {
    for (int m = 0; m <= storage_degree + 1; ++m) {
      for (int n = m + 1; n <= storage_degree + 1; ++n) {
        const int at = igrf_term_size * sh_term(n, m, storage_degree);
        const auto i = static_cast<std::size_t>(at);
        const long double d = static_cast<long double>(n - m);
        t[i + igrf_k1] = scalar_cast<S>(static_cast<long double>(2 * n - 1) / d);
        t[i + igrf_k2] = scalar_cast<S>(static_cast<long double>(n + m - 1) / d);
      }
    }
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
  /// The scatters of g_nm and of h_nm in the layout of storage degree D (compile time for the
  /// compiled-in table, run time for a run-time model: the same arithmetic, the same factors).
  static constexpr void make_scatter_pair(int n, int m, int storage_degree, scatter& g,
                                          scatter& h) noexcept {
    make_scatter_pair_from(n, m, storage_degree, schmidt(n, m), g, h);
  }
  /// The same from the Schmidt factor s = schmidt(n, m), made before.
  static constexpr void make_scatter_pair_from(int n, int m, int storage_degree, long double s,
                                               scatter& g, scatter& h) noexcept {
    const int D = storage_degree;
    const long double half_f = 0.5L * static_cast<long double>((n - m + 2) * (n - m + 1));
    const long double dz = static_cast<long double>(n - m + 1);
    if (m == 0) {
      g.add(sh_term(n + 1, 1, D), igrf_xV, s);
      g.add(sh_term(n + 1, 1, D), igrf_yW, s);
      g.add(sh_term(n + 1, 0, D), igrf_zV, dz * s);
      return;  // h_n0 does not exist
    }
    g.add(sh_term(n + 1, m + 1, D), igrf_xV, 0.5L * s);
    g.add(sh_term(n + 1, m + 1, D), igrf_yW, 0.5L * s);
    g.add(sh_term(n + 1, m - 1, D), igrf_xV, -half_f * s);
    g.add(sh_term(n + 1, m - 1, D), igrf_yW, half_f * s);
    g.add(sh_term(n + 1, m, D), igrf_zV, dz * s);
    h.add(sh_term(n + 1, m + 1, D), igrf_xW, 0.5L * s);
    h.add(sh_term(n + 1, m + 1, D), igrf_yV, -0.5L * s);
    h.add(sh_term(n + 1, m - 1, D), igrf_xW, -half_f * s);
    h.add(sh_term(n + 1, m - 1, D), igrf_yV, -half_f * s);
    h.add(sh_term(n + 1, m, D), igrf_zW, dz * s);
  }
  static constexpr std::array<scatter, 2 * igrf_num_coeffs> make_scatter() noexcept {
    std::array<scatter, 2 * igrf_num_coeffs> sc{};
    for (int n = 1; n <= igrf_storage_degree; ++n) {
      for (int m = 0; m <= n; ++m) {
        const int ig = 2 * tri(n, m), ih = ig + 1;
        make_scatter_pair(n, m, igrf_storage_degree, sc[static_cast<std::size_t>(ig)],
                          sc[static_cast<std::size_t>(ih)]);
      }
    }
    return sc;
  }

  /// The gradient layout's terms with their recursion factors (as make_prototype, to n'' = 15)
  /// and zero weights.
  static constexpr std::array<S, igrf_grad_term_size * igrf_grad_num_terms>
  make_grad_prototype() noexcept {
    std::array<S, igrf_grad_term_size * igrf_grad_num_terms> t{};
    for (int m = 0; m <= igrf_grad_degree; ++m) {
      for (int n = m + 1; n <= igrf_grad_degree; ++n) {
        const int at = igrf_grad_term_size * igrf_grad_term(n, m);
        const auto i = static_cast<std::size_t>(at);
        const long double d = static_cast<long double>(n - m);
        t[i + igrf_k1] = scalar_cast<S>(static_cast<long double>(2 * n - 1) / d);
        t[i + igrf_k2] = scalar_cast<S>(static_cast<long double>(n + m - 1) / d);
      }
    }
    return t;
  }

  static constexpr std::array<S, igrf_term_size* igrf_num_vw> prototype = make_prototype();
  static constexpr std::array<S, igrf_grad_term_size* igrf_grad_num_terms> grad_prototype =
      make_grad_prototype();
  /// scatter_of[2 tri(n, m)] for g_nm, [2 tri(n, m) + 1] for h_nm.
  static constexpr std::array<scatter, 2 * igrf_num_coeffs> scatter_of = make_scatter();
};

}  // namespace detail

}  // namespace dipole
