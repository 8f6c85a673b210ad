// The vector dipole, the frames and the rates allocate nothing: the pattern of
// test_no_alloc.cpp (a counting global operator new, Eigen's malloc guard live without NDEBUG)
// applied to the API of vector_dipole.hpp, frames.hpp and orbit_field_model::rate_O.
#ifdef NDEBUG
#error "test_no_alloc_vector must be built without NDEBUG, or Eigen's malloc guard is off"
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

// Every replaceable form (as in test_no_alloc.cpp), so that no allocation escapes the count
// and no pair mismatches (a sanitizer runtime would otherwise pair its own nothrow new with
// our delete).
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

TEMPLATE_TEST_CASE("the vector path, rates and gradients allocate nothing", "[alloc]", float,
                   double) {
  using S = TestType;
  using namespace dipole;
  const long before_probe = allocations.load();
  void* volatile probe = ::operator new(8);  // the counter works
  ::operator delete(probe);
  REQUIRE(allocations.load() == before_probe + 1);

  const long before = allocations.load();
  Eigen::internal::set_is_malloc_allowed(false);
  const orbit_params<S> p = report_case<S>();
  const orbit_field_model<S> model(p);
  const vector_dipole<S> dip = vector_dipole<S>::from_params(p);
  const vector_dipole<S> igrf =
      vector_dipole<S>::from_gauss_nT(S(-29350), S(-1410.3), S(4545.5), S(6371200));
  S sum = 0;
  for (long k = 0; k < 5400; ++k) {
    const S t = S(k);
    const state_N<S> s = circular_state_N(p, t);
    const S theta = earth_rotation_angle_rad(p, t);
    const Vector3<S> H = dcm_ON(s.r_N, s.v_N) * dip.field_N(s.r_N, theta);
    const Matrix3<S> G = dip.gradient_N(s.r_N, theta) + igrf.gradient_E(dcm_EN(theta) * s.r_N);
    Vector3<S> H_O, dH_O;
    model.field_and_rate_O(t, H_O, dH_O);
    sum += H[0] + G(0, 1) + dH_O[2] + model.rate_O(t)[1] + omega_ON_O(s.r_N, s.v_N)[1] +
           (dcm_NE(theta) * igrf.field_E(s.r_N))[2];
  }
  Eigen::internal::set_is_malloc_allowed(true);
  CHECK(allocations.load() == before);
  CHECK(std::isfinite(sum));
}
