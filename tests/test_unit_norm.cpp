// The direction cosines (eq. 4): unit norm on the report's run, and the defined edge cases.
#include <cmath>
#include <limits>

#include "dipole/dipole.hpp"
#include "support/catch.hpp"
#include "support/tolerance.hpp"

using namespace dipole;

namespace {
// The norm in a wider type, so that only unit_vector's rounding is measured.
template <class S>
using wider = std::conditional_t<std::is_same_v<S, float>, double, long double>;
}  // namespace

TEMPLATE_TEST_CASE("all 54000 default samples have unit norm within 2 eps", "[unit_norm]", float,
                   double) {
  using S = TestType;
  using W = wider<S>;
  const orbit_field_model<S> model(report_case<S>());
  W worst = 0;
  for (long k = 0; k < constants::report_samples; ++k) {
    const S t = S(k) * S(constants::report_dt_s);
    const Vector3<S> u = unit_vector(model.field_O(t));
    const W n = std::sqrt(W(u[0]) * W(u[0]) + W(u[1]) * W(u[1]) + W(u[2]) * W(u[2]));
    worst = std::max(worst, std::abs(n - W(1)));
  }
  INFO("worst |norm - 1| = " << double(worst) << " = " << double(worst / W(test::eps<S>))
                             << " eps");
  CHECK(worst <= W(test::unit_norm_bound<S>));
}

TEMPLATE_TEST_CASE("unit_vector edge cases are defined", "[unit_norm]", float, double,
                   long double) {
  using S = TestType;
  using V = Vector3<S>;
  const S inf = std::numeric_limits<S>::infinity();
  const S nan = std::numeric_limits<S>::quiet_NaN();

  SECTION("the zero vector gives the zero vector") {
    CHECK(unit_vector(V(V::Zero())).isZero(S(0)));
    CHECK(unit_vector(V(S(0), S(-0.0), S(0))).isZero(S(0)));
  }
  SECTION("any non-finite component gives NaN everywhere") {
    for (int k = 0; k < 3; ++k) {
      for (S bad : {nan, inf, -inf}) {
        V v(S(1), S(2), S(3));
        v[k] = bad;
        const V u = unit_vector(v);
        CHECK(std::isnan(u[0]));
        CHECK(std::isnan(u[1]));
        CHECK(std::isnan(u[2]));
      }
    }
  }
  SECTION("extreme magnitudes neither overflow nor underflow") {
    const S big = std::numeric_limits<S>::max() / S(2);
    const S tiny = std::numeric_limits<S>::denorm_min() * S(4);
    for (const V& v : {V(big, big, S(0)), V(tiny, S(0), -tiny), V(S(0), S(0), tiny)}) {
      const V u = unit_vector(v);
      REQUIRE(u.allFinite());
      CHECK(std::abs(u.norm() - S(1)) <= S(4) * test::eps<S>);  // 2 eps + Eigen's norm()
    }
  }
  SECTION("direction is kept") {
    const V v(S(3), S(-4), S(12));  // |v| = 13
    const V u = unit_vector(v);
    CHECK(std::abs(u[0] - S(3) / S(13)) <= S(2) * test::eps<S>);
    CHECK(std::abs(u[1] + S(4) / S(13)) <= S(2) * test::eps<S>);
    CHECK(std::abs(u[2] - S(12) / S(13)) <= S(2) * test::eps<S>);
  }
}
