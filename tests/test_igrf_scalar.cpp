// Every public IGRF, frame and geodetic template instantiated for float, double and long
// double under the project's warnings (-Wconversion -Wdouble-promotion -Werror), noexcept
// checked with std::declval, one of two TUs calling the API (a missing inline fails the link),
// and the allocation-free claim checked by counting calls to operator new.
#include "support/counting_new.hpp"  // first: the counting operator new, Eigen's malloc guard

#include "dipole/dipole.hpp"
#include "dipole/igrf_compare.hpp"
#include "support/catch.hpp"
#include "support/igrf_tolerance.hpp"

namespace dipole {
#define DIPOLE_INSTANTIATE(S)                                                                      \
  template class igrf_model<S>;                                                                    \
  template class igrf_series<S>;                                                                   \
  template struct result<igrf_model<S>, igrf_status>;                                              \
  template igrf_model_result<S> make_igrf_model(double, int,                                       \
                                                const igrf_coefficient_set&) noexcept;             \
  template igrf_model_result<S> make_igrf_model(double, const igrf_coefficient_set&) noexcept;     \
  template S igrf_gauss_coefficient_T<S>(const igrf_coefficient_set&, const igrf_time_point&,      \
                                         int) noexcept;                                            \
  template struct epoch_dipole<S>;                                                                 \
  template struct result<epoch_dipole<S>, igrf_status>;                                            \
  template epoch_dipole_result<S> make_epoch_dipole(double, const igrf_coefficient_set&) noexcept; \
  template Matrix3<S> dcm_NED_E_from_trig(const S&, const S&, const S&, const S&) noexcept;        \
  template Matrix3<S> dcm_NED_E(const S&, const S&) noexcept;                                      \
  template Matrix3<S> dcm_E_NED(const S&, const S&) noexcept;                                      \
  template Vector3<S> position_E_from_spherical(const S&, const S&, const S&) noexcept;            \
  template spherical_position<S> spherical_from_position_E(const Vector3<S>&) noexcept;            \
  template geocentric_point<S> geocentric_from_geodetic_trig(const S&, const S&, const S&,         \
                                                             const S&, const S&) noexcept;         \
  template geocentric_point<S> geocentric_from_geodetic(const geodetic_position<S>&) noexcept;     \
  template Vector3<S> position_E_from_geodetic(const geodetic_position<S>&) noexcept;              \
  template geodetic_position<S> geodetic_from_position_E(const Vector3<S>&) noexcept;              \
  template Matrix3<S> dcm_NEDgd_NEDgc_from_trig(const S&, const S&) noexcept;                      \
  template Matrix3<S> dcm_NEDgd_NEDgc(const S&) noexcept;                                          \
  template Vector3<S> model_field_O(const orbit_params<S>&, const igrf_model<S>&,                  \
                                    const S&) noexcept;                                            \
  template struct dipole_igrf_comparison<S>;                                                       \
  template dipole_igrf_comparison<S> compare_dipole_igrf(                                          \
      const orbit_params<S>&, const igrf_model<S>&, const S&, const S&, long) noexcept;
DIPOLE_INSTANTIATE(float)
DIPOLE_INSTANTIATE(double)
DIPOLE_INSTANTIATE(long double)
#undef DIPOLE_INSTANTIATE
}  // namespace dipole

using namespace dipole;

// test_igrf_scalar_b.cpp: the worst component error there against the official check values.
double igrf_worst_official_error_nT_from_other_tu();

TEST_CASE("the IGRF API called from a second TU gives the official check values",
          "[igrf][scalar]") {
  // Two TUs calling the API (a missing inline fails the link); the second one evaluates all
  // 400 official igrf14syn check values (read there: this TU replaces operator new), within
  // their 0.1 nT (tests/support/igrf_tolerance.hpp).
  const double worst = igrf_worst_official_error_nT_from_other_tu();
  INFO("worst component error " << worst << " nT");
  CHECK(worst <= test::igrf_official_nT);
}

TEMPLATE_TEST_CASE("IGRF calls are noexcept", "[igrf][scalar]", float, double) {
  using S = TestType;
  STATIC_REQUIRE(noexcept(make_igrf_model<S>(2025.0, 13, igrf14)));
  STATIC_REQUIRE(noexcept(make_epoch_dipole<S>(2025.0)));
  STATIC_REQUIRE(
      noexcept(std::declval<const igrf_model<S>&>().field_E(std::declval<const Vector3<S>&>())));
  STATIC_REQUIRE(noexcept(std::declval<const igrf_model<S>&>().field(
      std::declval<const S&>(), std::declval<const S&>(), std::declval<const S&>())));
  STATIC_REQUIRE(noexcept(std::declval<const igrf_model<S>&>().field_geodetic(
      std::declval<const geodetic_position<S>&>())));
  STATIC_REQUIRE(noexcept(std::declval<const epoch_dipole<S>&>().vector()));
  STATIC_REQUIRE(noexcept(dcm_NED_E<S>(std::declval<const S&>(), std::declval<const S&>())));
  STATIC_REQUIRE(noexcept(geodetic_from_position_E<S>(std::declval<const Vector3<S>&>())));
  STATIC_REQUIRE(noexcept(check_igrf_request(2000.0L, 13)));
  STATIC_REQUIRE(noexcept(std::declval<igrf_model<S>&>().rebuild(2025.0)));
  STATIC_REQUIRE(noexcept(
      std::declval<const igrf_series<S>&>().model_at(2025.0, std::declval<igrf_model<S>&>())));
}

TEMPLATE_TEST_CASE("building and evaluating a model allocates nothing", "[igrf][scalar][alloc]",
                   float, double) {
  using S = TestType;
  static const igrf_series<S> series;  // static storage: 250 KB, built before counting
  igrf_model<S> from_series;
  const long before = test::allocation_count.load();
  Eigen::internal::set_is_malloc_allowed(false);  // Eigen asserts on any allocation of its own
  const auto built = make_igrf_model<S>(2024.5);
  igrf_model<S> rebuilt;
  rebuilt.rebuild(1931.7, 10);
  series.model_at(2001.3, from_series);
  const auto ed = make_epoch_dipole<S>(2024.5);
  Vector3<S> sum = Vector3<S>::Zero();
  for (int k = 0; k < 100; ++k) {
    const S c = S(0.03) * S(k);
    sum += built.value.field(S(7e6), c, S(2) * c).B_NEDgc;
    sum += built.value.field_geodetic({c - S(1.5), c, S(4e5)}).B_E;
    sum += ed.value.vector().field_E(Vector3<S>(S(7e6), c, c));
    sum +=
        rebuilt.field_E(Vector3<S>(S(7e6), c, c)) + from_series.field_E(Vector3<S>(c, S(7e6), c));
    sum += geodetic_from_position_E<S>(Vector3<S>(S(7e6), c, c)).height_m * Vector3<S>::Ones();
  }
  const auto cmp =
      compare_dipole_igrf(ed.value.apply_to(report_case<S>()), built.value, S(0), S(10), 50);
  Eigen::internal::set_is_malloc_allowed(true);
  const long after = test::allocation_count.load();
  CHECK(cmp.samples == 50);
  CHECK(after == before);
  CHECK(sum.allFinite());
  // The counter counts: an allocation here would be seen.
  CHECK(test::allocation_counter_works());
}
