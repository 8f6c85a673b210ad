#pragma once
// The instruction-set levels the batch kernels (dipole/igrf_batch.hpp, dipole/sgp4_batch.hpp)
// are compiled for, and which of them this processor runs.

namespace dipole {

/// The instruction sets a batch kernel has a version for. `baseline` is the kernel compiled
/// with the including translation unit's own flags (SSE2 on a default x86-64 build, whatever
/// -march gives otherwise); the others exist only on x86-64 with GCC in a build that does not
/// already target AVX2 (DIPOLE_BATCH_MULTIVERSION). Like any header-only template code, the
/// kernels assume one set of instruction-set flags per binary: translation units built with
/// and without -mavx2 share the portable kernel's template instances.
enum class simd_level { baseline, avx2, avx512 };

/// The name of a level, for reports: "baseline", "avx2" or "avx512".
constexpr const char* simd_level_name(simd_level level) noexcept {
  return level == simd_level::avx512 ? "avx512" : level == simd_level::avx2 ? "avx2" : "baseline";
}

#if !defined(DIPOLE_BATCH_MULTIVERSION)
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__AVX2__)
#define DIPOLE_BATCH_MULTIVERSION 1
#else
#define DIPOLE_BATCH_MULTIVERSION 0
#endif
#endif

/// Whether this processor and build can run a kernel of the given level.
inline bool simd_supports(simd_level level) noexcept {
#if DIPOLE_BATCH_MULTIVERSION
  __builtin_cpu_init();  // idempotent; needed if called before libgcc's constructors ran
#endif
  switch (level) {
    case simd_level::baseline: return true;
#if DIPOLE_BATCH_MULTIVERSION
    case simd_level::avx2:  // with FMA (every AVX2 processor has it; the fast SGP4 uses it)
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case simd_level::avx512:  // x86-64-v4: F, CD, VL, DQ, BW
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512cd") &&
             __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512dq") &&
             __builtin_cpu_supports("avx512bw");
#else
    case simd_level::avx2:
    case simd_level::avx512: return false;
#endif
  }
  return false;
}

/// The widest level this processor and build support.
inline simd_level simd_widest_level() noexcept {
  if (simd_supports(simd_level::avx512)) return simd_level::avx512;
  if (simd_supports(simd_level::avx2)) return simd_level::avx2;
  return simd_level::baseline;
}

}  // namespace dipole
