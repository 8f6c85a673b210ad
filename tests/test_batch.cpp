// The batch path against the scalar one (docs/style.md, point 9), for float and double: the same
// samples within the bound stated in batch.hpp, over the report's run, over 1e7 samples and
// over random orbits, phases and grids; its rate against orbit_field_model::rate_O, automatic
// differentiation and finite differences; its bookkeeping (times, blocks, chunking) exact.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <type_traits>
#include <vector>

#include "dipole/dipole.hpp"
// After Eigen/Core, which this header does not include itself.
#include <unsupported/Eigen/AutoDiff>

#include "support/catch.hpp"
#include "support/numbers.hpp"
#include "support/tolerance.hpp"

namespace dipole {
// Every public class template instantiated (docs/style.md, point 6).
template class orbit_field_batch<float>;
template class orbit_field_batch<double>;
template class orbit_field_batch<long double>;
}  // namespace dipole

using namespace dipole;

namespace {
constexpr int M = orbit_field_batch<double>::block_size;

// batch.hpp's bound on |H_batch - H_scalar| per component over K, in epsilon of S, at sample
// k: (c0 + 2 (|u0| + |delta|) + (8 tau + 2 M |dt|)(w0 + |we|)) eps, tau = |t0| + (|k| + M)|dt|.
// c0 = 23 for the field: each path's (cos, sin) pair errs by one-ulp sin/cos, and the batch's
// also by its table's ulp and the rotation's three roundings: 8.5 u together, times
// |dH3/du| + |dH3/de| <= 4K, plus 6 u of products per path: 46 u = 23 eps. The phase terms:
// u |u0| + 4 u w0 tau per path (t, w0 t and the sum rounded), times 2K, for both paths.
template <class S>
double field_bound_over_K(const orbit_field_batch<S>& b, std::int64_t k, double c0 = 23) {
  const orbit_field_model<S>& m = b.model();
  const double w = std::abs(double(m.mean_motion_rad_s())) + std::abs(double(m.earth_rate_rad_s()));
  const double dt = std::abs(double(b.dt_s()));
  const double tau = std::abs(double(b.t0_s())) + double(std::abs(k) + M) * dt;
  const double phase0 = std::abs(double(m.arg_lat0_rad())) + std::abs(double(m.dipole_phase_rad()));
  return (c0 + 2 * phase0 + (8 * tau + 2 * M * dt) * w) * double(test::eps<S>);
}
// The rate in units of K (w0 + |we|): the same phase terms (|d rate/du|, |d rate/de| <= 2 K w),
// and c0 = 33: 17 eps of trig as above plus ~8 roundings of quantities <= 2 K w per path.
template <class S>
double rate_bound_over_Kw(const orbit_field_batch<S>& b, std::int64_t k) {
  return field_bound_over_K(b, k, 33);
}
// The unit vector: |d(H/|H|)| <= 2 |dH| / |H|, |dH|_2 <= 1.23 x the H3 bound (H1, H2 have half
// its sensitivity) and |H| >= K: 2.5 x the bound; plus both paths' rounding of h / |h| (scale,
// three squares and two sums, root, quotient: ~4.25 u each): 5 eps.
template <class S>
double unit_bound(const orbit_field_batch<S>& b, std::int64_t k) {
  return 2.5 * field_bound_over_K(b, k) + 5 * double(test::eps<S>);
}

// dH/dt of the double scalar model by forward-mode automatic differentiation at t. (The
// library builds AutoDiff scalars from double constants, so AD runs on double.)
using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
Eigen::Vector3d ad_rate(const orbit_field_model<AD>& m, double t) {
  const Vector3<AD> H = m.field_O(AD(t, 1, 0));
  return {H[0].derivatives()[0], H[1].derivatives()[0], H[2].derivatives()[0]};
}

// In long double, where the difference of two float, double or nearby long double values is
// exact (Sterbenz) or within its last bit.
template <class S>
double max_abs_diff(const Vector3<S>& a, S x, S y, S z) {
  using L = long double;
  return double(
      std::max({std::abs(L(a[0]) - L(x)), std::abs(L(a[1]) - L(y)), std::abs(L(a[2]) - L(z))}));
}

// Compares one sample of a batch (H, and unit and rate if given) with the scalar paths.
template <class S>
struct checker {
  const orbit_field_batch<S>& b;
  orbit_field_model<AD> ad;
  double K, Kw;
  double worst_H = 0, worst_u = 0, worst_r = 0;  // observed error / bound, for the messages

  explicit checker(const orbit_field_batch<S>& batch, const orbit_params<S>& p)
      : b(batch), ad(p.template cast<double>().template cast<AD>()) {
    const orbit_field_model<S>& m = b.model();
    K = double(m.field_scale_T());
    Kw = K * (std::abs(double(m.mean_motion_rad_s())) + std::abs(double(m.earth_rate_rad_s())));
  }

  // r == nullptr skips the rate. The rate is compared with orbit_field_model::rate_O (the
  // same type, the same formula: the batch's bound) and, for float and double, with AD.
  void sample(std::int64_t k, const S* H, const S* u, const S* r) {
    const S t = b.time_s(k);
    const Vector3<S> H_ref = b.model().field_O(t);
    const double e_H = max_abs_diff(H_ref, H[0], H[1], H[2]) / (K * field_bound_over_K(b, k));
    worst_H = std::max(worst_H, e_H);
    if (u) {
      const double e_u = max_abs_diff(unit_vector(H_ref), u[0], u[1], u[2]) / unit_bound(b, k);
      worst_u = std::max(worst_u, e_u);
    }
    if (r) {
      const double e_rO =
          max_abs_diff(b.model().rate_O(t), r[0], r[1], r[2]) / (Kw * rate_bound_over_Kw(b, k));
      worst_r = std::max(worst_r, e_rO);
    }
    if (r && !std::is_same_v<S, long double>) {
      // AD runs on the double model at the same t and the same S-valued parameters: for
      // float, the float scalar path's own error against it (its bound, docs/errata.md, in units
      // of K w as in test_autodiff.cpp) adds to the batch's bound against that path.
      const double w = Kw / K;
      const double own =
          std::is_same_v<S, double> ? 0.0 : double(test::field_bound_over_K<S>(S(w), t));
      const double e_r =
          max_abs_diff(ad_rate(ad, double(t)), double(r[0]), double(r[1]), double(r[2])) /
          (Kw * (rate_bound_over_Kw(b, k) + own));
      worst_r = std::max(worst_r, e_r);
    }
  }
  void require_within() const {
    INFO("worst error / bound: H " << worst_H << ", unit " << worst_u << ", rate " << worst_r);
    CHECK(worst_H <= 1.0);
    CHECK(worst_u <= 1.0);
    CHECK(worst_r <= 1.0);
  }
};

// Structure-of-arrays storage for n samples of every output.
template <class S>
struct columns_storage {
  std::vector<S> t, H[3], u[3], r[3];
  explicit columns_storage(std::size_t n) : t(n) {
    for (int c = 0; c < 3; ++c) {
      H[c].assign(n, S(0));
      u[c].assign(n, S(0));
      r[c].assign(n, S(0));
    }
  }
  field_columns<S> all() {
    return {t.data(),    H[0].data(), H[1].data(), H[2].data(), u[0].data(),
            u[1].data(), u[2].data(), r[0].data(), r[1].data(), r[2].data()};
  }
  void get(std::size_t i, S* h, S* uu, S* rr) const {
    for (std::size_t c = 0; c < 3; ++c) {
      h[c] = H[c][i];
      uu[c] = u[c][i];
      rr[c] = r[c][i];
    }
  }
};

template <class S>
orbit_params<S> random_batch_params(std::mt19937_64& rng) {
  auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  using dipole::test::numbers::pi;
  orbit_params<double> p = report_case<double>();
  p.moment_Wbm = uni(1e15, 1e16);
  p.mu_m3_s2 = uni(1e14, 1e15);
  p.inclination_rad = uni(0, pi);
  p.radius_m = uni(6.4e6, 5e7);
  p.earth_rate_rad_s = uni(-1e-4, 1e-4);
  p.tilt_rad = uni(0, pi);
  p.raan_rad = uni(-2 * pi, 2 * pi);
  p.arg_lat0_rad = uni(-2 * pi, 2 * pi);
  p.gmst0_rad = uni(-2 * pi, 2 * pi);
  p.pole_lon_rad = uni(-pi, pi);
  return p.cast<S>();
}
}  // namespace

TEMPLATE_TEST_CASE("batch equals the scalar path over the report's run", "[batch]", float, double) {
  using S = TestType;
  const orbit_params<S> p = report_case<S>();
  const S dt = scalar_cast<S>(constants::report_dt_s);
  const orbit_field_batch<S> b(p, S(0), dt);
  const auto n = static_cast<std::size_t>(constants::report_samples);
  columns_storage<S> out(n);
  b.fill(0, n, out.all());
  checker<S> check(b, p);
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<std::int64_t>(i);
    S H[3], u[3], r[3];
    out.get(i, H, u, r);
    check.sample(k, H, u, r);
    // The time column is the documented t0 + S(k) dt, bit for bit.
    REQUIRE(out.t[i] == S(0) + static_cast<S>(k) * dt);
  }
  check.require_within();
  // The bound is no looser than the scalar path's own (docs/errata.md, tolerance.hpp) at the run's
  // end, so the batch is as accurate as field_O.
  const S w = b.model().mean_motion_rad_s() + b.model().earth_rate_rad_s();
  CHECK(field_bound_over_K(b, std::int64_t(n)) <=
        2 * double(test::field_bound_over_K<S>(w, b.time_s(std::int64_t(n)))));
}

TEMPLATE_TEST_CASE("batch equals the scalar path over 1e7 samples, streamed", "[batch][long]",
                   float, double) {
  using S = TestType;
  const orbit_params<S> p = report_case<S>();
  const orbit_field_batch<S> b(p, S(0), scalar_cast<S>(constants::report_dt_s));
  const std::int64_t n = 10'000'000;
  checker<S> check(b, p);
  std::int64_t next = 0, compared = 0;
  bool blocks_ok = true;
  b.stream(0, std::size_t(n), batch_output::time | batch_output::unit | batch_output::rate,
           [&](const field_block<S>& blk) {
             // Blocks are contiguous, non-empty, at most M long and end on multiples of M.
             const std::int64_t end = blk.k0 + std::int64_t(blk.size);
             blocks_ok = blocks_ok && blk.k0 == next && blk.size >= 1 && blk.size <= M &&
                         (end % M == 0 || end == n) && blk.t_s && blk.ux && blk.dHx_T_s;
             next = end;
             // Sparse comparison, to keep the test fast: every sample of every 64th block and
             // every 101st sample elsewhere (both sweep all phases of the table and anchors).
             const bool whole = (blk.k0 / M) % 64 == 0;
             for (std::size_t j = 0; j < blk.size; ++j) {
               const std::int64_t k = blk.k0 + std::int64_t(j);
               if (!whole && k % 101 != 0) continue;
               const S H[3] = {blk.Hx_T[j], blk.Hy_T[j], blk.Hz_T[j]};
               const S u[3] = {blk.ux[j], blk.uy[j], blk.uz[j]};
               const S r[3] = {blk.dHx_T_s[j], blk.dHy_T_s[j], blk.dHz_T_s[j]};
               check.sample(k, H, u, r);
               blocks_ok = blocks_ok && blk.t_s[j] == b.time_s(k);
               ++compared;
             }
           });
  CHECK(blocks_ok);
  CHECK(next == n);
  CHECK(compared > 250'000);
  check.require_within();
}

TEMPLATE_TEST_CASE("batch equals the scalar path for random orbits, phases and grids", "[batch]",
                   float, double) {
  using S = TestType;
  std::mt19937_64 rng(0xBA7C4ULL);
  auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  for (int trial = 0; trial < 200; ++trial) {
    const orbit_params<S> p = random_batch_params<S>(rng);
    // Negative and positive t0, dt and k, up to ~1e5 s from the epoch.
    const S t0 = S(uni(-5e4, 5e4)), dt = S(uni(-20, 20));
    const auto k0 = static_cast<std::int64_t>(uni(-2000, 2000));
    const orbit_field_batch<S> b(p, t0, dt);
    const std::size_t n = 700;  // crosses two or three anchors from an arbitrary offset
    columns_storage<S> out(n);
    b.fill(k0, n, out.all());
    checker<S> check(b, p);
    for (std::size_t i = 0; i < n; ++i) {
      S H[3], u[3], r[3];
      out.get(i, H, u, r);
      check.sample(k0 + std::int64_t(i), H, u, r);
    }
    check.require_within();
  }
}

TEMPLATE_TEST_CASE("batch results do not depend on how the run is cut or stored", "[batch]", float,
                   double) {
  using S = TestType;
  std::mt19937_64 rng(0xC07ULL);
  const orbit_params<S> p = random_batch_params<S>(rng);
  const orbit_field_batch<S> b(p, S(-123.25), S(0.75));
  const std::int64_t k0 = -1000;
  const std::size_t n = 3000;
  columns_storage<S> whole(n);
  b.fill(k0, n, whole.all());

  SECTION("fill in random pieces") {
    columns_storage<S> pieces(n);
    std::size_t i = 0;
    while (i < n) {
      const std::size_t len = std::min<std::size_t>(n - i, std::size_t(rng() % 600));
      field_columns<S> c = pieces.all();
      for (S** col : {&c.t_s, &c.Hx_T, &c.Hy_T, &c.Hz_T, &c.ux, &c.uy, &c.uz, &c.dHx_T_s,
                      &c.dHy_T_s, &c.dHz_T_s})
        *col += i;
      b.fill(k0 + std::int64_t(i), len, c);
      i += len;
    }
    CHECK(pieces.t == whole.t);
    for (int c = 0; c < 3; ++c) {
      CHECK(pieces.H[c] == whole.H[c]);
      CHECK(pieces.u[c] == whole.u[c]);
      CHECK(pieces.r[c] == whole.r[c]);
    }
  }
  SECTION("stream gives the same numbers as fill") {
    std::size_t mismatches = 0, seen = 0;
    b.stream(k0, n, batch_output::time | batch_output::unit | batch_output::rate,
             [&](const field_block<S>& blk) {
               for (std::size_t j = 0; j < blk.size; ++j, ++seen) {
                 const auto i = static_cast<std::size_t>(blk.k0 - k0) + j;
                 mismatches += blk.t_s[j] != whole.t[i] || blk.Hx_T[j] != whole.H[0][i] ||
                               blk.Hy_T[j] != whole.H[1][i] || blk.Hz_T[j] != whole.H[2][i] ||
                               blk.ux[j] != whole.u[0][i] || blk.uz[j] != whole.u[2][i] ||
                               blk.dHx_T_s[j] != whole.r[0][i] || blk.dHz_T_s[j] != whole.r[2][i];
               }
             });
    CHECK(seen == n);
    CHECK(mismatches == 0);
  }
  SECTION("stream leaves out what is not asked for") {
    bool nulls = true;
    b.stream(k0, 10, batch_output::field, [&](const field_block<S>& blk) {
      nulls = nulls && !blk.t_s && !blk.ux && !blk.uy && !blk.uz && !blk.dHx_T_s && blk.Hx_T;
    });
    CHECK(nulls);
  }
  SECTION("Eigen 3 x N matrices hold the same numbers") {
    Eigen::Matrix<S, 3, Eigen::Dynamic> H(3, Eigen::Index(n)), u(3, Eigen::Index(n));
    b.fill(k0, H, u);
    Eigen::Matrix<S, 3, Eigen::Dynamic> H_only(3, Eigen::Index(n));
    b.fill(k0, H_only);
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const auto c = Eigen::Index(i);
      for (int r = 0; r < 3; ++r)
        mismatches += H(r, c) != whole.H[std::size_t(r)][i] || H_only(r, c) != H(r, c) ||
                      u(r, c) != whole.u[std::size_t(r)][i];
    }
    CHECK(mismatches == 0);
  }
  SECTION("the unit vector without H, and H alone, are the same numbers") {
    std::vector<S> ux(n), uy(n), uz(n), hx(n), hy(n), hz(n);
    field_columns<S> c;
    c.ux = ux.data();
    c.uy = uy.data();
    c.uz = uz.data();
    b.fill(k0, n, c);
    field_columns<S> h;
    h.Hx_T = hx.data();
    h.Hy_T = hy.data();
    h.Hz_T = hz.data();
    b.fill(k0, n, h);
    CHECK(ux == whole.u[0]);
    CHECK(uz == whole.u[2]);
    CHECK(hx == whole.H[0]);
    CHECK(hz == whole.H[2]);
  }
  SECTION("n = 0 writes nothing") {
    const S sentinel = S(-7);
    std::vector<S> x(4, sentinel);
    field_columns<S> c;
    c.Hx_T = c.Hy_T = c.Hz_T = x.data();
    b.fill(k0, 0, c);
    CHECK(x == std::vector<S>(4, sentinel));
    int calls = 0;
    b.stream(k0, 0, batch_output::field, [&](const field_block<S>&) { ++calls; });
    CHECK(calls == 0);
  }
}

TEMPLATE_TEST_CASE("batch rate against finite differences of the field", "[batch][rate]", float,
                   double) {
  using S = TestType;
  using L = long double;
  std::mt19937_64 rng(0xFDULL);
  for (int trial = 0; trial < 20; ++trial) {
    const orbit_params<S> p = random_batch_params<S>(rng);
    const orbit_field_batch<S> b(p, S(0), S(3.5));
    const orbit_field_model<L> mL(p.template cast<L>());  // the same S-valued parameters
    const L K = mL.field_scale_T();
    const L w = std::abs(mL.mean_motion_rad_s()) + std::abs(mL.earth_rate_rad_s());
    const std::int64_t k0 = 1000;  // t ~ 3500 s
    const std::size_t n = 300;
    columns_storage<S> out(n);
    b.fill(k0, n, out.all());
    for (std::size_t i = 0; i < n; i += 7) {
      const std::int64_t k = k0 + std::int64_t(i);
      const L t = L(b.time_s(k));
      // Five-point central difference of the long double field, step h = 0.25 s.
      const L h = 0.25L;
      const Vector3<L> fd = (mL.field_O(t - 2 * h) - mL.field_O(t + 2 * h) +
                             L(8) * (mL.field_O(t + h) - mL.field_O(t - h))) /
                            (12 * h);
      // Truncation h^4/30 |H^(5)| with |H^(n)| <= 4 K w^n (the components are sums of
      // sinusoids in u +- e, u, e with amplitudes summing to <= 2 x 2K); rounding: 1.5/h
      // times the long double field bound; the batch's rate against the exact one: its bound
      // against AD plus the scalar path's own bound in units of K w (test_autodiff.cpp).
      const L trunc = h * h * h * h / 30 * 4 * K * w * w * w * w * w;
      const L round = L(1.5) / h * test::field_bound_over_K<L>(w, t + 2 * h) * K;
      const L own =
          L(rate_bound_over_Kw(b, k) + double(test::field_bound_over_K<S>(S(w), S(t)))) * K * w;
      const L tol = trunc + round + own;
      CHECK(std::abs(fd[0] - L(out.r[0][i])) <= tol);
      CHECK(std::abs(fd[1] - L(out.r[1][i])) <= tol);
      CHECK(std::abs(fd[2] - L(out.r[2][i])) <= tol);
    }
  }
}

TEST_CASE("long double batch equals the long double scalar path", "[batch]") {
  using S = long double;
  const orbit_params<S> p = report_case<S>();
  const orbit_field_batch<S> b(p, S(0), S(0.1L));
  const std::size_t n = 5000;
  columns_storage<S> out(n);
  b.fill(0, n, out.all());
  checker<S> check(b, p);
  for (std::size_t i = 0; i < n; ++i) {
    S H[3], u[3], r[3];
    out.get(i, H, u, r);
    check.sample(std::int64_t(i), H, u, r);
  }
  check.require_within();
}

TEST_CASE("batch_output flags and noexcept", "[batch]") {
  constexpr batch_output all = batch_output::time | batch_output::unit | batch_output::rate;
  STATIC_REQUIRE(has(all, batch_output::unit));
  STATIC_REQUIRE(has(all, batch_output::time | batch_output::rate));
  STATIC_REQUIRE(!has(batch_output::unit, batch_output::rate));
  STATIC_REQUIRE(has(batch_output::rate, batch_output::field));
  using B = orbit_field_batch<double>;
  STATIC_REQUIRE(noexcept(B(std::declval<const orbit_params<double>&>(), 0.0, 1.0)));
  STATIC_REQUIRE(noexcept(std::declval<const B&>().fill(0, 1, field_columns<double>{})));
  auto quiet = [](const field_block<double>&) noexcept {};
  auto loud = [](const field_block<double>&) {};
  STATIC_REQUIRE(noexcept(std::declval<const B&>().stream(0, 1, batch_output::field, quiet)));
  STATIC_REQUIRE(!noexcept(std::declval<const B&>().stream(0, 1, batch_output::field, loud)));
}
