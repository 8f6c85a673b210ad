// Evaluating the report's 54000 samples allocates nothing: a test-only global operator new
// counts every allocation, and Eigen's runtime malloc guard asserts on any of its own (it is
// silent under NDEBUG, so this TU is built without it; docs/style.md, point 10).
#include "support/counting_new.hpp"  // first: it sets up Eigen's malloc guard

#include "dipole/dipole.hpp"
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
