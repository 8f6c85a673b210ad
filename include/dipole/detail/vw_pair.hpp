#pragma once
// The (V, W) pair of the spherical-harmonic recursion (dipole/igrf_model.hpp): an Eigen array
// where Eigen keeps two T in one vector register, two plain scalars elsewhere, with the same
// element-wise operations in the same order either way (so both round alike).

#include <type_traits>

#include <Eigen/Core>

// Inlines a small function (the synthesis' per-term lambdas) even at -Os, where a call per
// term would double a microcontroller's instruction count (docs/embedded.md).
#if !defined(DIPOLE_ALWAYS_INLINE)
#if defined(__GNUC__)
#define DIPOLE_ALWAYS_INLINE __attribute__((always_inline))
#else
#define DIPOLE_ALWAYS_INLINE
#endif
#endif

namespace dipole::detail {

/// Whether Eigen holds an Array<T, 2, 1> in one vector register (two doubles under SSE2 or
/// AArch64 NEON; never float on x86, whose smallest packet is 4 floats, nor a scalar-only
/// target such as a Cortex-M).
template <class T, bool = std::is_floating_point_v<T>>
struct vectorised_pair_t : std::false_type {};
template <class T>
struct vectorised_pair_t<T, true>
    : std::bool_constant<Eigen::internal::unpacket_traits<
                             typename Eigen::internal::find_best_packet<T, 2>::type>::size == 2> {};
template <class T>
inline constexpr bool vectorised_pair = vectorised_pair_t<T>::value;

/// Two scalars with the element-wise operations the recursion uses on Eigen::Array<T, 2, 1>.
template <class T>
struct scalar_pair {
  T v, w;
  scalar_pair() = default;
  scalar_pair(const T& v_, const T& w_) : v(v_), w(w_) {}
  static scalar_pair Constant(const T& c) { return {c, c}; }
  T& operator[](int i) { return i == 0 ? v : w; }
  const T& operator[](int i) const { return i == 0 ? v : w; }
  scalar_pair reverse() const { return {w, v}; }
  scalar_pair& operator+=(const scalar_pair& o) {
    v += o.v;
    w += o.w;
    return *this;
  }
  friend scalar_pair operator+(const scalar_pair& a, const scalar_pair& b) {
    return {a.v + b.v, a.w + b.w};
  }
  friend scalar_pair operator-(const scalar_pair& a, const scalar_pair& b) {
    return {a.v - b.v, a.w - b.w};
  }
  friend scalar_pair operator*(const scalar_pair& a, const scalar_pair& b) {
    return {a.v * b.v, a.w * b.w};
  }
  template <class F>
  friend scalar_pair operator*(const F& f, const scalar_pair& a) {
    return {f * a.v, f * a.w};
  }
};

}  // namespace dipole::detail
