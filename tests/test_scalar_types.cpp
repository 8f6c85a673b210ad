// Every public template instantiated for float, double and long double (docs/style.md, point 6), in
// a TU built with -Wconversion -Wdouble-promotion -Werror, so a double literal in float code
// fails the build. Also one of two TUs that call the API, to catch a missing inline.
#include "dipole/dipole.hpp"
#include "support/catch.hpp"
#include "support/tolerance.hpp"

namespace dipole {
template struct orbit_params<float>;
template struct orbit_params<double>;
template struct orbit_params<long double>;
template class orbit_field_model<float>;
template class orbit_field_model<double>;
template class orbit_field_model<long double>;
template Vector3<float> unit_vector(const Vector3<float>&) noexcept;
template Vector3<double> unit_vector(const Vector3<double>&) noexcept;
template Vector3<long double> unit_vector(const Vector3<long double>&) noexcept;
template param_error validate(const orbit_params<float>&) noexcept;
template param_error validate(const orbit_params<double>&) noexcept;
template param_error validate(const orbit_params<long double>&) noexcept;
}  // namespace dipole

using namespace dipole;

double field_from_other_tu(double t);  // test_scalar_types_b.cpp

TEMPLATE_TEST_CASE("the scalar types agree with each other", "[scalar]", float, long double) {
  using S = TestType;
  const orbit_field_model<double> ref(report_case<double>());
  const orbit_field_model<S> m(report_case<S>());
  for (int k = 0; k < 54000; k += 997) {
    const double t = k * 0.1;
    const Eigen::Vector3d H = ref.field_O(t);
    const Vector3<S> Hs = m.field_O(S(t));
    // The wider of the two types' bound, since both err.
    const double tol = double(test::field_bound_over_K<S>(S(1.2e-3), S(t))) * ref.field_scale_T() +
                       test::field_bound_over_K<double>(1.2e-3, t) * ref.field_scale_T();
    CHECK((Hs.template cast<double>() - H).norm() <= tol);
  }
}

TEST_CASE("the API called from a second TU gives the report's H1 at t = 0", "[scalar]") {
  // Two TUs calling the API (a missing inline fails the link); the value is checked against
  // C1, H1(0) = K sin(i - eps) = K cos(11.7 deg) with K = Me / r0^3 of the report's case,
  // written out here: the closed form's bound at t = 0, 45 eps K (tolerance.hpp).
  const double r0 = 6918140.0, K = 7.943e15 / (r0 * r0 * r0);
  const double expect = K * std::cos(11.7 * 3.14159265358979323846 / 180);
  CHECK(std::abs(field_from_other_tu(0.0) - expect) <= test::field_bound_over_K<double>(0, 0) * K);
}

TEST_CASE("the calls that are noexcept say so", "[scalar]") {
  STATIC_REQUIRE(noexcept(std::declval<const orbit_field_model<double>&>().field_O(0.0)));
  STATIC_REQUIRE(noexcept(unit_vector(std::declval<const Vector3<float>&>())));
  STATIC_REQUIRE(noexcept(validate(std::declval<const orbit_params<double>&>())));
  STATIC_REQUIRE(noexcept(report_case<float>(20)));
  STATIC_REQUIRE(noexcept(orbit_field_model<float>(std::declval<const orbit_params<float>&>())));
}
