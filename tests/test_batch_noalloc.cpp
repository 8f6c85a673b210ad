// The batch path allocates nothing (STYLE.md point 10): every global operator new is counted,
// and Eigen's own allocations trip EIGEN_RUNTIME_NO_MALLOC, which is live only without NDEBUG.
#undef NDEBUG
#define EIGEN_RUNTIME_NO_MALLOC
#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

#include "dipole/dipole.hpp"
#include "support/catch.hpp"

namespace {
std::size_t allocations = 0;
}  // namespace

// Every replaceable form, so that no allocation escapes the count and no pair mismatches
// (a sanitizer runtime would otherwise pair its own nothrow new with our delete).
void* operator new(std::size_t size) {
  ++allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  ++allocations;
  return std::malloc(size ? size : 1);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept {
  return operator new(size, tag);
}
void* operator new(std::size_t size, std::align_val_t a) {
  ++allocations;
  const auto align = static_cast<std::size_t>(a);
  if (void* p = std::aligned_alloc(align, (size + align - 1) / align * align)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t a) { return operator new(size, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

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
  // The counter works: a direct call (not elidable like a new-expression) is seen.
  const std::size_t before_probe = allocations;
  void* volatile probe = ::operator new(8);
  ::operator delete(probe);
  REQUIRE(allocations == before_probe + 1);

  const std::size_t before = allocations;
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
  CHECK(allocations == before);
  CHECK(std::isfinite(sum));
}
