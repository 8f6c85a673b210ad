#pragma once
// Scalar types the library accepts, and the Eigen aliases it uses.

#include <type_traits>

#include <Eigen/Core>

namespace Eigen {
template <typename DerivativeType>
class AutoDiffScalar;  // forward declaration: used only to admit it as a scalar
}  // namespace Eigen

namespace dipole {

/// True for the scalar types the library is written for: the standard floating-point types and
/// Eigen::AutoDiffScalar (for derivatives). Integers are rejected at compile time.
template <class S>
struct is_scalar : std::is_floating_point<S> {};
template <class D>
struct is_scalar<Eigen::AutoDiffScalar<D>> : std::true_type {};
template <class S>
inline constexpr bool is_scalar_v = is_scalar<S>::value;

#define DIPOLE_REQUIRE_SCALAR(S)                                                 \
  static_assert(::dipole::is_scalar_v<S>,                                        \
                "dipole: the scalar type must be float, double, long double or " \
                "Eigen::AutoDiffScalar")

/// A long double constant narrowed once to S. An AutoDiffScalar is built from its own real type
/// (S::Real), so that no implicit narrowing hides in the call.
template <class S>
constexpr S scalar_cast(long double x) noexcept {
  if constexpr (std::is_floating_point_v<S>) {
    return static_cast<S>(x);
  } else {
    return S(static_cast<typename S::Real>(x));
  }
}

/// A double computed at run time, converted to S in one step: no long double in between (a
/// runtime long double is x87 code on x86-64 and a software quad on AArch64 and RISC-V). The
/// value is the same as scalar_cast's (widening a double is exact), the code is not.
template <class S>
constexpr S scalar_from_double(double x) noexcept {
  if constexpr (std::is_floating_point_v<S>) {
    return static_cast<S>(x);
  } else {
    return S(static_cast<typename S::Real>(x));
  }
}

template <class S>
using Vector3 = Eigen::Matrix<S, 3, 1>;
template <class S>
using Matrix3 = Eigen::Matrix<S, 3, 3>;

}  // namespace dipole
