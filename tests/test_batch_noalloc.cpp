// The batch path allocates nothing (docs/style.md, point 10): every global operator new is counted,
// and Eigen's own allocations trip EIGEN_RUNTIME_NO_MALLOC, which is live only without NDEBUG.
#include "support/counting_new.hpp"  // first: it sets up Eigen's malloc guard

#include <cstddef>
#include <vector>

#include "dipole/dipole.hpp"
#include "support/catch.hpp"

using namespace dipole;

TEMPLATE_TEST_CASE("the batch calls do not allocate", "[batch][alloc]", float, double) {
  using S = TestType;
  const std::size_t n = 3000;
  std::vector<S> col[10];
  for (auto& c : col) c.assign(n, S(0));
  Eigen::Matrix<S, 3, Eigen::Dynamic> H(3, Eigen::Index(n)), u(3, Eigen::Index(n));
  field_columns<S> all{col[0].data(), col[1].data(), col[2].data(), col[3].data(), col[4].data(),
                       col[5].data(), col[6].data(), col[7].data(), col[8].data(), col[9].data()};
  S sum = S(0);
  REQUIRE(dipole::test::allocation_counter_works());

  const long before = dipole::test::allocation_count.load();
  Eigen::internal::set_is_malloc_allowed(false);
  {
    const orbit_field_batch<S> b(report_case<S>(), S(0), S(0.1));
    b.fill(-77, n, all);
    b.fill(5, H);
    b.fill(5, H, u);
    b.stream(-300, n, batch_output::time | batch_output::unit | batch_output::rate,
             [&](const field_block<S>& blk) { sum += blk.Hz_T[blk.size - 1]; });
  }
  Eigen::internal::set_is_malloc_allowed(true);
  CHECK(dipole::test::allocation_count.load() == before);
  CHECK(std::isfinite(sum));
}
