// Evaluating the report's 54000 samples allocates nothing: a test-only global operator new
// counts every allocation, and Eigen's runtime malloc guard asserts on any of its own (it is
// silent under NDEBUG, so this TU is built without it; docs/style.md, point 10).
#include "support/counting_new.hpp"  // first: it sets up Eigen's malloc guard

#include "dipole/dipole.hpp"
#include "dipole/sh_model.hpp"
#include "support/catch.hpp"

using dipole::test::allocation_count;

TEMPLATE_TEST_CASE("54000 samples allocate nothing", "[alloc]", float, double) {
  using S = TestType;
  // The counter works: an allocation here is seen.
  REQUIRE(dipole::test::allocation_counter_works());

  const long before = allocation_count.load();
  Eigen::internal::set_is_malloc_allowed(false);
  const dipole::orbit_params<S> p = dipole::report_case<S>();
  const bool valid = dipole::validate(p).ok();
  const dipole::orbit_field_model<S> model(p);
  S sum = 0;
  for (long k = 0; k < 54000; ++k) {
    const dipole::Vector3<S> u = dipole::unit_vector(model.field_O(S(k) * S(0.1)));
    sum += u[2];
  }
  Eigen::internal::set_is_malloc_allowed(true);
  CHECK(allocation_count.load() == before);
  CHECK(valid);
  CHECK(std::isfinite(sum));
}

TEMPLATE_TEST_CASE("a run-time model allocates at construction only, not to evaluate", "[alloc]",
                   float, double) {
  using S = TestType;
  // Made (allocating) before the count starts: IGRF-14 copied into run-time storage.
  const auto table = dipole::make_sh_coefficient_table(dipole::igrf14);
  REQUIRE(table.ok());
  auto built = dipole::make_sh_model<S>(2027.0, table.value.set());
  REQUIRE(built.ok());
  const long before = allocation_count.load();
  Eigen::internal::set_is_malloc_allowed(false);
  S sum = 0;
  for (int k = 0; k < 1000; ++k) {
    const dipole::Vector3<S> r(S(7e6), S(1e3) * S(k), S(-2e6));
    sum += built.value.field_E(r)[2] + built.value.field_and_rate_E(r).dB_dt_E[0] +
           built.value.field(S(7e6), S(0.001) * S(k), S(1)).B_NEDgc[1] +
           built.value.field_and_gradient_E(r).G_E(0, 1);
  }
  // The batch and the circle of latitude: their scratch is on the stack.
  S x[21], y[21], z[21], c[21], s[21], b[6][21];
  for (int k = 0; k < 21; ++k) {
    x[k] = S(7e6), y[k] = S(1e4) * S(k), z[k] = S(1e6);
    c[k] = std::cos(S(0.3) * S(k)), s[k] = std::sin(S(0.3) * S(k));
  }
  built.value.field_and_rate_E_batch(21, x, y, z, b[0], b[1], b[2], b[3], b[4], b[5]);
  sum += b[3][20];
  built.value.field_E_batch(21, x, y, z, b[0], b[1], b[2]);
  sum += b[2][20];
  built.value.field_and_rate_circle_E(S(6e6), S(1e6), 21, c, s, b[0], b[1], b[2], b[3], b[4], b[5]);
  sum += b[5][20];
  built.value.field_circle_E(S(6e6), S(1e6), 21, c, s, b[0], b[1], b[2]);
  sum += b[1][20];
  // A rebuild at another year and at a lower degree reuses the storage.
  const bool rebuilt = built.value.rebuild(2021.5, 8, table.value.set()).ok();
  Eigen::internal::set_is_malloc_allowed(true);
  CHECK(allocation_count.load() == before);
  CHECK(rebuilt);
  CHECK(std::isfinite(sum));
}
