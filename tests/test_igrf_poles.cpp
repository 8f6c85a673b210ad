// The poles, where polar orbits pass: colatitude exactly 0 and 180 deg gives a finite field,
// equal to the limit along the same meridian (docs/igrf-notes.md, "Poles"). Pins the known failure
// classes: NaN at latitude 90 (ppigrf) and ~1e27 near the poles (a 1/sin(theta) somewhere).
#include <cmath>

#include "dipole/igrf.hpp"
#include "dipole/params.hpp"
#include "support/catch.hpp"
#include "support/igrf_tolerance.hpp"

using namespace dipole;

TEMPLATE_TEST_CASE("at colatitude 0 and 180 deg the field is finite and is the meridian limit",
                   "[igrf][poles]", float, double) {
  using S = TestType;
  const S delta = deg_to_rad<S>(1e-6L);  // a micro-degree
  for (const S year : {S(1900), S(1987.3), S(2025), S(2034.9)}) {
    const auto m = make_igrf_model<S>(double(year)).value;
    for (const S r : {S(6371200), S(6878137), S(2.6e7)}) {
      for (const long double lon_deg : {0.0L, 37.5L, -120.0L, 180.0L, 271.0L}) {
        const S lon = deg_to_rad<S>(lon_deg);
        for (const bool north : {true, false}) {
          INFO("year " << year << " r " << r << " lon " << lon_deg << (north ? " N" : " S"));
          const S pole = north ? S(0) : deg_to_rad<S>(180.0L);
          const S step = north ? delta : -delta;
          const geocentric_ned_field<S> f0 = m.field(r, pole, lon);
          REQUIRE(f0.B_NEDgc.allFinite());
          REQUIRE(f0.B_E.allFinite());
          const S F = f0.B_NEDgc.norm();
          CHECK(F > S(1e-7));  // at least 100 nT (nonzero)
          CHECK(F < S(1e-4));  // at most 100000 nT: no blow-up
          const Vector3<S> B1 = m.field(r, pole + step, lon).B_NEDgc;
          const Vector3<S> B2 = m.field(r, pole + S(2) * step, lon).B_NEDgc;
          // B is smooth along the meridian through the pole, so B(0) = 2 B(d) - B(2 d) + O(d^2);
          // d^2 |B''| <= (3e-8)^2 * 15^2 |B| is far below rounding, so the bound is the rounding
          // of the four syntheses involved (1 + 2 + 1).
          const S bound = S(4) * test::igrf_synthesis_rel<S> * F;
          CHECK((f0.B_NEDgc - (S(2) * B1 - B2)).norm() <= bound);
          // And the micro-degree point is close: the field turns with the frame by at most
          // ~15 d |B| (degree 13), plus rounding.
          CHECK((f0.B_NEDgc - B1).norm() <=
                S(15) * delta * F + S(2) * test::igrf_synthesis_rel<S> * F);
        }
      }
    }
  }
}

TEMPLATE_TEST_CASE("at the pole the Earth-fixed field does not depend on the meridian",
                   "[igrf][poles]", float, double) {
  using S = TestType;
  const auto m = make_igrf_model<S>(2020.0).value;
  const S r = S(7e6);
  // Colatitude 0: the position is exactly (0, 0, r) for every longitude.
  const Vector3<S> B_axis = m.field_E(Vector3<S>(S(0), S(0), r));
  for (const long double lon_deg : {0.0L, 90.0L, 200.0L}) {
    CHECK(m.field(r, S(0), deg_to_rad<S>(lon_deg)).B_E == B_axis);
  }
  // The horizontal field at the pole has the same size along every meridian; only its
  // north/east split turns with the meridian.
  const Vector3<S> n0 = m.field_NEDgc(r, S(0), S(0));
  const Vector3<S> n1 = m.field_NEDgc(r, S(0), deg_to_rad<S>(90.0L));
  CHECK(std::abs(std::hypot(n0[0], n0[1]) - std::hypot(n1[0], n1[1])) <=
        test::short_formula_rel<S> * n0.norm());
  CHECK(n0[2] == n1[2]);  // down is -z at both
  CHECK(std::abs(n0[2] + B_axis[2]) <= test::short_formula_rel<S> * n0.norm());
}
