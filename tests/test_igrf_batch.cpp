// igrf_field_E_batch (include/dipole/igrf_batch.hpp) against the one-point synthesis
// igrf_model::field_E (itself checked against the official values and GeographicLib in
// test_igrf_official.cpp and test_igrf_geographiclib.cpp): the same value at every point, for
// any count (0, 1, a tail that is not a multiple of the lane width), at the poles, in place,
// without touching the outputs past count, and on every instruction-set level this processor
// runs (simd_level).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "dipole/igrf.hpp"
#include "dipole/igrf_batch.hpp"
#include "dipole/igrf_series.hpp"
#include "dipole/wmm2025.hpp"
#include "support/catch.hpp"
#include "support/igrf_tolerance.hpp"

using namespace dipole;

namespace {

template <class S>
struct soa_points {
  std::vector<S> x, y, z;
  void add(S px, S py, S pz) {
    x.push_back(px);
    y.push_back(py);
    z.push_back(pz);
  }
  std::size_t size() const { return x.size(); }
};

/// Poles, axis points, then random points uniform on spheres of radius 0.9 a to 6 a.
template <class S>
soa_points<S> test_points(std::size_t count) {
  soa_points<S> p;
  const S r = S(6.9e6);
  p.add(S(0), S(0), r);   // north pole
  p.add(S(0), S(0), -r);  // south pole
  p.add(r, S(0), S(0));
  p.add(S(0), -r, S(0));
  p.add(S(0), S(0), S(6.3712e6));  // pole at the reference radius
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  while (p.size() < count) {
    const double radius = 6.3712e6 * (0.9 + 5.1 * u(rng));
    const double c = 2.0 * u(rng) - 1.0, s = std::sqrt(1.0 - c * c);
    const double lon = 6.283185307179586 * u(rng);
    p.add(static_cast<S>(radius * s * std::cos(lon)), static_cast<S>(radius * s * std::sin(lon)),
          static_cast<S>(radius * c));
  }
  p.x.resize(count), p.y.resize(count), p.z.resize(count);
  return p;
}

using test::may_fuse;

/// The portable kernel at Lanes points a time.
template <class S, int Lanes>
struct lanes_kernel {
  static constexpr std::size_t width = static_cast<std::size_t>(Lanes);
  void operator()(const igrf_model<S>& m, std::size_t n, const S* x, const S* y, const S* z, S* bx,
                  S* by, S* bz) const {
    igrf_field_E_batch_lanes<S, Lanes>(m, n, x, y, z, bx, by, bz);
  }
};

/// A simd_level's kernel (the caller checks igrf_batch_supports first).
template <class S>
struct level_kernel {
  static constexpr std::size_t width = 32;  // at least any level's lane count
  simd_level level;
  void operator()(const igrf_model<S>& m, std::size_t n, const S* x, const S* y, const S* z, S* bx,
                  S* by, S* bz) const {
    REQUIRE(igrf_field_E_batch_at(level, m, n, x, y, z, bx, by, bz));
  }
};

/// Checks a batch kernel at every prefix length in `counts` against field_E.
template <class S, class Kernel>
void check_against_field_E(const igrf_model<S>& model, const std::vector<std::size_t>& counts,
                           const Kernel& kernel = {}) {
  const soa_points<S> p = test_points<S>(counts.back());
  const S sentinel = S(-7.25);  // a value the batch never writes
  for (const std::size_t n : counts) {
    INFO("lane width (or bound) " << Kernel::width << ", count " << n);
    const std::size_t room = n + Kernel::width;  // room past count
    std::vector<S> bx(room, sentinel), by(room, sentinel), bz(room, sentinel);
    // Inputs of exactly n points, freshly allocated: under ASan a read past them fails.
    const auto end = static_cast<std::ptrdiff_t>(n);
    const std::vector<S> x(p.x.begin(), p.x.begin() + end), y(p.y.begin(), p.y.begin() + end),
        z(p.z.begin(), p.z.begin() + end);
    kernel(model, n, x.data(), y.data(), z.data(), bx.data(), by.data(), bz.data());
    std::size_t mismatches = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const Vector3<S> B = model.field_E(Vector3<S>(p.x[k], p.y[k], p.z[k]));
      const Vector3<S> Bb(bx[k], by[k], bz[k]);
      if (!may_fuse) {
        // The same operations in the same order, rounded the same way: bit for bit.
        if (!(Bb == B)) ++mismatches;
      } else {
        // Each path within the synthesis rounding bound of the exact sum: twice that apart.
        if (!((Bb - B).norm() <= test::igrf_two_syntheses_rel<S> * B.norm())) ++mismatches;
      }
    }
    CHECK(mismatches == 0);
    std::size_t touched = 0;
    for (std::size_t k = n; k < room; ++k)
      if (bx[k] != sentinel || by[k] != sentinel || bz[k] != sentinel) ++touched;
    CHECK(touched == 0);
  }
}

}  // namespace

TEMPLATE_TEST_CASE("the batch gives field_E's value at every point, tail and poles included",
                   "[igrf][batch]", float, double) {
  using S = TestType;
  constexpr int L = igrf_batch_default_lanes<S>;
  const auto ul = static_cast<std::size_t>(L);
  const std::vector<std::size_t> counts = {0, 1, 2, ul - 1, ul, ul + 1, 2 * ul + 3, 1000 + ul - 1};
  for (const int degree : {1, 2, 8, 13}) {
    for (const double year : {1900.0, 1987.3, 2025.0, 2034.9}) {
      INFO("degree " << degree << ", year " << year);
      const auto built = make_igrf_model<S>(year, degree);
      REQUIRE(built.ok());
      check_against_field_E(built.value, counts, lanes_kernel<S, L>{});
    }
  }
  // Other lane widths, odd ones too: the kernel is the same for any width.
  const auto m = make_igrf_model<S>(2020.5).value;
  check_against_field_E(m, {0, 1, 7}, lanes_kernel<S, 1>{});
  check_against_field_E(m, {0, 1, 2, 3, 4, 11}, lanes_kernel<S, 3>{});
  check_against_field_E(m, {0, 1, 15, 16, 17, 40}, lanes_kernel<S, 16>{});
}

TEMPLATE_TEST_CASE("every instruction-set level this processor runs gives field_E's value",
                   "[igrf][batch][simd]", float, double) {
  using S = TestType;
  // Counts around the widest kernel's 16 lanes and the AVX2 kernel's 8.
  const std::vector<std::size_t> counts = {0, 1, 7, 8, 9, 15, 16, 17, 35, 1000};
  std::size_t levels_run = 0;
  for (const simd_level level : {simd_level::baseline, simd_level::avx2, simd_level::avx512}) {
    INFO("level " << simd_level_name(level));
    if (!igrf_batch_supports(level)) {
      // Refused without touching the outputs.
      const soa_points<S> p = test_points<S>(3);
      std::vector<S> b(3, S(-7.25));
      CHECK_FALSE(igrf_field_E_batch_at(level, make_igrf_model<S>(2020.0).value, 3, p.x.data(),
                                        p.y.data(), p.z.data(), b.data(), b.data(), b.data()));
      CHECK(b == std::vector<S>(3, S(-7.25)));
      WARN("level " << simd_level_name(level) << " not run: this processor or build lacks it");
      continue;
    }
    ++levels_run;
    for (const int degree : {1, 13}) {
      for (const double year : {1987.3, 2034.9}) {
        INFO("degree " << degree << ", year " << year);
        const auto built = make_igrf_model<S>(year, degree);
        REQUIRE(built.ok());
        check_against_field_E(built.value, counts, level_kernel<S>{level});
      }
    }
  }
  CHECK(levels_run >= 1);
  // The default call runs the widest level: the same values as that level's kernel.
  CHECK(igrf_batch_supports(igrf_batch_level()));
  const auto m = make_igrf_model<S>(2003.0).value;
  const soa_points<S> p = test_points<S>(77);
  std::vector<S> b1(3 * 77), b2(3 * 77);
  igrf_field_E_batch(m, 77, p.x.data(), p.y.data(), p.z.data(), b1.data(), b1.data() + 77,
                     b1.data() + 154);
  REQUIRE(igrf_field_E_batch_at(igrf_batch_level(), m, 77, p.x.data(), p.y.data(), p.z.data(),
                                b2.data(), b2.data() + 77, b2.data() + 154));
  CHECK(b1 == b2);
}

TEMPLATE_TEST_CASE("the batch works in place and reads nothing for count 0", "[igrf][batch]", float,
                   double) {
  using S = TestType;
  const auto m = make_igrf_model<S>(2015.0).value;
  soa_points<S> p = test_points<S>(13);
  const soa_points<S> original = p;
  // In place: the field overwrites the positions.
  igrf_field_E_batch(m, p.size(), p.x.data(), p.y.data(), p.z.data(), p.x.data(), p.y.data(),
                     p.z.data());
  std::size_t mismatches = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vector3<S> B = m.field_E(Vector3<S>(original.x[k], original.y[k], original.z[k]));
    // As in the test above: bit for bit unless the build may fuse a * b + c.
    const S bound = may_fuse ? test::igrf_two_syntheses_rel<S> * B.norm() : S(0);
    if (!((Vector3<S>(p.x[k], p.y[k], p.z[k]) - B).norm() <= bound)) ++mismatches;
  }
  CHECK(mismatches == 0);
  // count 0 with null arrays: nothing is read or written.
  igrf_field_E_batch<S>(m, 0, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr);
}

TEMPLATE_TEST_CASE("a model that failed to build gives NaN in the batch, as field_E does",
                   "[igrf][batch]", float, double) {
  using S = TestType;
  const auto bad = make_igrf_model<S>(1800.0);  // before the first epoch
  REQUIRE_FALSE(bad.ok());
  const soa_points<S> p = test_points<S>(5);
  std::vector<S> bx(5), by(5), bz(5);
  igrf_field_E_batch(bad.value, 5, p.x.data(), p.y.data(), p.z.data(), bx.data(), by.data(),
                     bz.data());
  for (std::size_t k = 0; k < 5; ++k) {
    CHECK(std::isnan(bx[k]));
    CHECK(std::isnan(by[k]));
    CHECK(std::isnan(bz[k]));
  }
}

namespace {

/// Years for the series batch: a day of 1 Hz samples (one segment), a minute across an epoch,
/// every epoch instant, uniform years over the set's whole span (the SV extrapolation too), and
/// years the series refuses, interleaved so that blocks mix segments and refusals.
std::vector<double> series_years(const igrf_coefficient_set& set, std::size_t random_count) {
  std::vector<double> t;
  const double seconds_per_year = 365.25 * 86400.0;
  for (int k = 0; k < 300; ++k) t.push_back(2025.3 + 288.0 * k / seconds_per_year);
  const double epoch = set.first_year() + double(set.epoch_step_years) * (set.num_epochs - 1);
  for (int k = -40; k <= 40; ++k) t.push_back(epoch + k / seconds_per_year);
  for (int e = 0; e < set.num_epochs; ++e)
    t.push_back(set.first_year() + double(set.epoch_step_years) * e);
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(set.first_year(), set.valid_until_year);
  for (std::size_t k = 0; k < random_count; ++k) {
    t.push_back(u(rng));
    if (k % 37 == 0) t.push_back(set.first_year() - 0.5);      // refused: before the first epoch
    if (k % 53 == 0) t.push_back(set.valid_until_year + 1.0);  // refused: past the validity
  }
  return t;
}

/// Checks igrf_series_field_E_batch_at(level) against series.field_E at every point and year.
template <class S>
void check_series_batch(simd_level level, const igrf_series<S>& series,
                        const igrf_coefficient_set& set, const std::vector<double>& years,
                        const std::vector<std::size_t>& counts) {
  const soa_points<S> p = test_points<S>(years.size());
  const S sentinel = S(-7.25);
  for (const std::size_t n : counts) {
    INFO("count " << n);
    const auto end = static_cast<std::ptrdiff_t>(n);
    const std::vector<double> t(years.begin(), years.begin() + end);
    const std::vector<S> x(p.x.begin(), p.x.begin() + end), y(p.y.begin(), p.y.begin() + end),
        z(p.z.begin(), p.z.begin() + end);
    std::vector<S> bx(n + 1, sentinel), by(n + 1, sentinel), bz(n + 1, sentinel);
    REQUIRE(igrf_series_field_E_batch_at(level, series, n, t.data(), x.data(), y.data(), z.data(),
                                         bx.data(), by.data(), bz.data()));
    std::size_t mismatches = 0, refused = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const Vector3<S> r(x[k], y[k], z[k]);
      const Vector3<S> B = series.field_E(t[k], r);
      const Vector3<S> Bb(bx[k], by[k], bz[k]);
      if (!series.status_at(t[k]).ok()) {
        ++refused;
        if (!(std::isnan(Bb[0]) && std::isnan(Bb[1]) && std::isnan(Bb[2]))) ++mismatches;
      } else if (!may_fuse) {
        // The same sums (the same operations in the same order), combined the same way.
        if (!(Bb == B)) ++mismatches;
      } else {
        // Each path's two sums within a synthesis' rounding of the segment's end fields, plus
        // 3 roundings of the combination (test_igrf_series.cpp's bound), twice: relative to the
        // largest of the fields at the year and at the segment's ends.
        const igrf_time_point when(set, static_cast<long double>(t[k]));
        const double T_k = set.first_year() + double(set.epoch_step_years) * when.column;
        const S scale = std::max({B.norm(), series.field_E(T_k, r).norm(),
                                  series.field_E(T_k + double(set.epoch_step_years), r).norm()});
        const S eps = std::numeric_limits<S>::epsilon();
        if (!((Bb - B).norm() <= S(2) * (test::igrf_two_syntheses_rel<S> + S(8) * eps) * scale))
          ++mismatches;
      }
    }
    CHECK(mismatches == 0);
    if (n == years.size()) CHECK(refused > 0);
    CHECK(bx[n] == sentinel);  // nothing written past count
    CHECK(by[n] == sentinel);
    CHECK(bz[n] == sentinel);
  }
}

}  // namespace

TEMPLATE_TEST_CASE("the series batch gives series.field_E's value at every point's own year",
                   "[igrf][batch][series]", float, double) {
  using S = TestType;
  for (const igrf_coefficient_set* set : {&igrf14, &wmm2025}) {
    INFO(set->name);
    const auto series = std::make_unique<igrf_series<S>>(*set);  // ~250 KB: not on the stack
    REQUIRE(series->status().ok());
    const std::vector<double> years = series_years(*set, 400);
    std::size_t levels_run = 0;
    for (const simd_level level : {simd_level::baseline, simd_level::avx2, simd_level::avx512}) {
      INFO("level " << simd_level_name(level));
      if (!igrf_batch_supports(level)) {
        std::vector<S> b(3, S(-7.25));
        const double t[3] = {2020.0, 2021.0, 2022.0};
        const soa_points<S> p = test_points<S>(3);
        CHECK_FALSE(igrf_series_field_E_batch_at(level, *series, 3, t, p.x.data(), p.y.data(),
                                                 p.z.data(), b.data(), b.data(), b.data()));
        CHECK(b == std::vector<S>(3, S(-7.25)));
        continue;
      }
      ++levels_run;
      // Around the 32-point block and the lane counts, and everything.
      check_series_batch(level, *series, *set, years, {0, 1, 5, 31, 32, 33, 100, years.size()});
    }
    CHECK(levels_run >= 1);
    // Other blocks (one point: every segment alone; 512: many points per segment) give the same
    // values as the default's.
    const soa_points<S> p = test_points<S>(years.size());
    const std::size_t n = years.size();
    std::vector<S> b32(3 * n), b1(3 * n), b512(3 * n);
    igrf_series_field_E_batch(*series, n, years.data(), p.x.data(), p.y.data(), p.z.data(),
                              b32.data(), b32.data() + n, b32.data() + 2 * n);
    igrf_series_field_E_batch<1>(*series, n, years.data(), p.x.data(), p.y.data(), p.z.data(),
                                 b1.data(), b1.data() + n, b1.data() + 2 * n);
    igrf_series_field_E_batch<512>(*series, n, years.data(), p.x.data(), p.y.data(), p.z.data(),
                                   b512.data(), b512.data() + n, b512.data() + 2 * n);
    std::size_t differ = 0;
    for (std::size_t k = 0; k < 3 * n; ++k) {
      const bool nan = std::isnan(b32[k]);
      // Bit for bit unless the build may fuse (then, two paths' bound of check_series_batch).
      const S bound =
          may_fuse
              ? S(4) *
                    (test::igrf_two_syntheses_rel<S> + S(8) * std::numeric_limits<S>::epsilon()) *
                    std::abs(b32[k])
              : S(0);
      for (const S other : {b1[k], b512[k]})
        if (nan ? !std::isnan(other) : !(std::abs(other - b32[k]) <= bound)) ++differ;
    }
    CHECK(differ == 0);
  }
}

TEMPLATE_TEST_CASE("the series batch works in place, at a lower degree too",
                   "[igrf][batch][series]", float, double) {
  using S = TestType;
  const auto series = std::make_unique<igrf_series<S>>(8);
  REQUIRE(series->status().ok());
  const std::vector<double> years = series_years(igrf14, 50);
  soa_points<S> p = test_points<S>(years.size());
  const soa_points<S> original = p;
  igrf_series_field_E_batch(*series, p.size(), years.data(), p.x.data(), p.y.data(), p.z.data(),
                            p.x.data(), p.y.data(), p.z.data());
  std::size_t mismatches = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vector3<S> B =
        series->field_E(years[k], Vector3<S>(original.x[k], original.y[k], original.z[k]));
    const Vector3<S> Bb(p.x[k], p.y[k], p.z[k]);
    if (std::isnan(B[0])) {
      if (!std::isnan(Bb[0])) ++mismatches;
      continue;
    }
    // Bit for bit unless the build may fuse a * b + c: then the test above's bound, with the
    // segment ends' fields taken as at most twice |B| (degree 8, r >= 0.9 a, 5-year steps).
    const S bound =
        may_fuse
            ? S(4) * (test::igrf_two_syntheses_rel<S> + S(8) * std::numeric_limits<S>::epsilon()) *
                  B.norm()
            : S(0);
    if (!((Bb - B).norm() <= bound)) ++mismatches;
  }
  CHECK(mismatches == 0);
  igrf_series_field_E_batch<32, S>(*series, 0, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr,
                                   nullptr);
}

TEMPLATE_TEST_CASE("a series that failed to build gives NaN in the series batch",
                   "[igrf][batch][series]", float, double) {
  using S = TestType;
  const auto bad = std::make_unique<igrf_series<S>>(14);  // beyond IGRF-14's degree 13
  REQUIRE_FALSE(bad->status().ok());
  const double t[3] = {1950.0, 2020.0, 2026.5};
  const soa_points<S> p = test_points<S>(3);
  std::vector<S> bx(3, S(1)), by(3, S(1)), bz(3, S(1));
  igrf_series_field_E_batch(*bad, 3, t, p.x.data(), p.y.data(), p.z.data(), bx.data(), by.data(),
                            bz.data());
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(std::isnan(bx[k]));
    CHECK(std::isnan(by[k]));
    CHECK(std::isnan(bz[k]));
  }
}
