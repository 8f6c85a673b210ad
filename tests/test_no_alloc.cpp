// Evaluating the report's 54000 samples allocates nothing: a test-only global operator new
// counts every allocation, and Eigen's runtime malloc guard asserts on any of its own (it is
// silent under NDEBUG, so this TU is built without it; STYLE.md point 10).
#ifdef NDEBUG
#error "test_no_alloc must be built without NDEBUG, or Eigen's malloc guard is off"
#endif
#define EIGEN_RUNTIME_NO_MALLOC

#include <atomic>
#include <cstdlib>
#include <new>

#include "dipole/dipole.hpp"
#include "support/catch.hpp"

namespace {
std::atomic<long> allocations{0};
}

// Every replaceable form, so that no allocation escapes the count and no pair mismatches
// (a sanitizer runtime would otherwise pair its own nothrow new with our delete).
void* operator new(std::size_t n) {
  ++allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++allocations;
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t& tag) noexcept {
  return operator new(n, tag);
}
void* operator new(std::size_t n, std::align_val_t a) {
  ++allocations;
  const std::size_t align = static_cast<std::size_t>(a);
  if (void* p = std::aligned_alloc(align, (n + align - 1) / align * align)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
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

TEMPLATE_TEST_CASE("54000 samples allocate nothing", "[alloc]", float, double) {
  using S = TestType;
  // The counter works: an allocation here is seen.
  const long before_probe = allocations.load();
  void* volatile probe = ::operator new(8);  // a direct call: not elidable like a new-expression
  ::operator delete(probe);
  REQUIRE(allocations.load() == before_probe + 1);

  const long before = allocations.load();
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
  CHECK(allocations.load() == before);
  CHECK(valid);
  CHECK(std::isfinite(sum));
}
