// igrf_field_E_batch (include/dipole/igrf_batch.hpp) against the one-point synthesis
// igrf_model::field_E (itself checked against the official values and GeographicLib in
// test_igrf_official.cpp and test_igrf_geographiclib.cpp): the same value at every point, for
// any count (0, 1, a tail that is not a multiple of the lane width), at the poles, in place,
// and without touching the outputs past count.
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <random>
#include <vector>

#include "dipole/igrf.hpp"
#include "dipole/igrf_batch.hpp"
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

/// True if the two paths may round differently: a build that contracts a * b + c into one
/// fused operation may do so in one path and not the other.
constexpr bool may_fuse =
#if defined(__FMA__) || defined(__FP_FAST_FMA) || defined(__FP_FAST_FMAF)
    true;
#else
    false;
#endif

/// Checks the batch of `Lanes` at every prefix length in `counts` against field_E.
template <class S, int Lanes>
void check_against_field_E(const igrf_model<S>& model, const std::vector<std::size_t>& counts) {
  const soa_points<S> p = test_points<S>(counts.back());
  const S sentinel = S(-7.25);  // a value the batch never writes
  for (const std::size_t n : counts) {
    INFO("lanes " << Lanes << ", count " << n);
    const std::size_t room = n + static_cast<std::size_t>(Lanes);  // room past count
    std::vector<S> bx(room, sentinel), by(room, sentinel), bz(room, sentinel);
    // Inputs of exactly n points, freshly allocated: under ASan a read past them fails.
    const auto end = static_cast<std::ptrdiff_t>(n);
    const std::vector<S> x(p.x.begin(), p.x.begin() + end), y(p.y.begin(), p.y.begin() + end),
        z(p.z.begin(), p.z.begin() + end);
    igrf_field_E_batch<S, Lanes>(model, n, x.data(), y.data(), z.data(), bx.data(), by.data(),
                                 bz.data());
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
      check_against_field_E<S, L>(built.model, counts);
    }
  }
  // Other lane widths, odd ones too: the kernel is the same for any width.
  const auto m = make_igrf_model<S>(2020.5).model;
  check_against_field_E<S, 1>(m, {0, 1, 7});
  check_against_field_E<S, 3>(m, {0, 1, 2, 3, 4, 11});
  check_against_field_E<S, 16>(m, {0, 1, 15, 16, 17, 40});
}

TEMPLATE_TEST_CASE("the batch works in place and reads nothing for count 0", "[igrf][batch]", float,
                   double) {
  using S = TestType;
  const auto m = make_igrf_model<S>(2015.0).model;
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
  igrf_field_E_batch(bad.model, 5, p.x.data(), p.y.data(), p.z.data(), bx.data(), by.data(),
                     bz.data());
  for (std::size_t k = 0; k < 5; ++k) {
    CHECK(std::isnan(bx[k]));
    CHECK(std::isnan(by[k]));
    CHECK(std::isnan(bz[k]));
  }
}
