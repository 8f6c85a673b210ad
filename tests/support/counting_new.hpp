#pragma once
// A test-only global operator new that counts allocations, for the no-allocation tests.
// Include it first, in exactly one TU of a test executable (it defines the global operators),
// and build that TU without NDEBUG: Eigen's runtime malloc guard is silent under NDEBUG.
#ifdef NDEBUG
#error "a no-allocation test must be built without NDEBUG, or Eigen's malloc guard is off"
#endif
#ifndef EIGEN_RUNTIME_NO_MALLOC
#define EIGEN_RUNTIME_NO_MALLOC
#endif

#include <atomic>
#include <cstdlib>
#include <new>

namespace dipole::test {
inline std::atomic<long> allocation_count{0};
}  // namespace dipole::test

// Every replaceable form, so that no allocation escapes the count and no pair mismatches (a
// sanitizer runtime would otherwise pair its own nothrow new with our delete).
void* operator new(std::size_t n) {
  ++dipole::test::allocation_count;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++dipole::test::allocation_count;
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t& tag) noexcept {
  return operator new(n, tag);
}
void* operator new(std::size_t n, std::align_val_t a) {
  ++dipole::test::allocation_count;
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

namespace dipole::test {
/// True if the counter sees a direct call to operator new (which, unlike a new-expression,
/// the compiler may not elide): proves the replacement is the one in use.
inline bool allocation_counter_works() {
  const long before = allocation_count.load();
  void* volatile probe = ::operator new(8);
  ::operator delete(probe);
  return allocation_count.load() == before + 1;
}
}  // namespace dipole::test
