// The embedded proof: the library's headers, unchanged, on a Cortex-M4F (single-precision FPU)
// without an OS, run under QEMU (-M mps2-an386) by scripts/embedded. In float: the orbit-frame
// dipole and its unit vector over samples of the report's run, IGRF-14 at one epoch at degree
// 13 and 6 (full table, and the two-column "flight" set), the magnetometer model; SGP4 in
// double (software double on this FPU); WMM2025 at one epoch at degree 12 and 6, and IGRF-14's
// analytic gradient (field_and_gradient_E) at degree 13, in float. Each result is printed through semihosting as one line of
// the exact bit patterns:
//   <tag> <index...> <hex word>...
// (32-bit words for float, 64-bit for double), which tests/embedded/compare.cpp checks against
// the host's double results. And per part the deepest stack use (a painted stack).
//
// Built with DIPOLE_EMBEDDED_PARTS (a bit mask: 1 dipole, 2 IGRF full table, 4 SGP4, 8 IGRF
// flight set, 16 magnetometer, 32 WMM2025, 64 IGRF gradient) to measure each part's size alone; with DIPOLE_EMBEDDED_COUNT each
// evaluation runs once between calls of count_mark(), whose address scripts/embedded finds in
// QEMU's instruction trace to count the instructions between them.
#include <cmath>
#include <cstdint>
#include <cstring>

#include "cases.hpp"
#include "semihosting.hpp"

#ifndef DIPOLE_EMBEDDED_PARTS
#define DIPOLE_EMBEDDED_PARTS 127
#endif
#define PARTS_ALL 127
#define PART_DIPOLE ((DIPOLE_EMBEDDED_PARTS & 1) != 0)
#define PART_IGRF ((DIPOLE_EMBEDDED_PARTS & 2) != 0)
#define PART_SGP4 ((DIPOLE_EMBEDDED_PARTS & 4) != 0)
#define PART_IGRF_FLIGHT ((DIPOLE_EMBEDDED_PARTS & 8) != 0)
#define PART_MAGNETOMETER ((DIPOLE_EMBEDDED_PARTS & 16) != 0)
#define PART_WMM ((DIPOLE_EMBEDDED_PARTS & 32) != 0)
#define PART_GRADIENT ((DIPOLE_EMBEDDED_PARTS & 64) != 0)
#define PART_SH_MODEL (PART_IGRF || PART_IGRF_FLIGHT || PART_WMM || PART_GRADIENT)

#if PART_DIPOLE
#include "dipole/direction.hpp"
#include "dipole/orbit_field.hpp"
#include "dipole/params.hpp"
#endif
#if PART_SH_MODEL
#include "dipole/igrf.hpp"
#endif
#if PART_WMM
#include "dipole/wmm2025.hpp"
#endif
#if PART_IGRF_FLIGHT
#include "flight_igrf.hpp"
#endif
#if PART_MAGNETOMETER
#include "dipole/magnetometer.hpp"
#endif
#if PART_SGP4
#include "dipole/sgp4.hpp"
#include "dipole/tle.hpp"
#endif

extern "C" std::uint32_t __stack_limit[], __stack_top[];

namespace {

namespace c = embedded_cases;

// --- Output: one line per result, the exact bits in hex. ---

class line {
 public:
  explicit line(const char* tag) noexcept { append(tag); }
  line& word(const char* w) noexcept {
    put(' ');
    append(w);
    return *this;
  }
  line& index(int i) noexcept {
    char digits[12];
    int n = 0;
    unsigned u = i < 0 ? 0u - static_cast<unsigned>(i) : static_cast<unsigned>(i);
    do {
      digits[n++] = static_cast<char>('0' + u % 10u);
      u /= 10u;
    } while (u != 0u);
    append(" ");
    if (i < 0) append("-");
    while (n > 0) put(digits[--n]);
    return *this;
  }
  line& value(float x) noexcept {
    std::uint32_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    return hex(bits, 8);
  }
  line& value(double x) noexcept {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    return hex(bits, 16);
  }
  void print() noexcept {
    put('\n');
    buf_[len_] = '\0';
    embedded::write0(buf_);
  }

 private:
  line& hex(std::uint64_t bits, int digits) noexcept {
    put(' ');
    for (int k = digits - 1; k >= 0; --k) put("0123456789abcdef"[(bits >> (4 * k)) & 0xFu]);
    return *this;
  }
  void append(const char* s) noexcept {
    while (*s != '\0') put(*s++);
  }
  void put(char ch) noexcept {
    if (len_ + 1 < sizeof buf_) buf_[len_++] = ch;
  }
  char buf_[160];
  std::size_t len_ = 0;
};

// An input the compiler cannot see through, so every case is computed on the target (GCC
// would otherwise fold constant calls of sinf and friends on the build machine).
template <class T>
T opaque(T x) noexcept {
  volatile T v = x;
  return v;
}

// --- Stack: paint below the current stack pointer, run a part, find the deepest word touched.

constexpr std::uint32_t paint = 0xC0FFEE11u;

__attribute__((noinline)) void paint_stack() noexcept {
  if (DIPOLE_EMBEDDED_COUNT) return;  // the instruction count is not about painting
  std::uint32_t* sp;
  asm volatile("mov %0, sp" : "=r"(sp));
  for (std::uint32_t* p = __stack_limit; p < sp - 16; ++p) *p = paint;
}

__attribute__((noinline)) std::uint32_t stack_used_bytes() noexcept {
  const std::uint32_t* p = __stack_limit;
  while (*p == paint) ++p;
  return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(__stack_top) -
                                    reinterpret_cast<std::uintptr_t>(p));
}

// The deepest stack use [bytes, from the top of the stack] of what ran since paint_stack().
void report_stack(const char* part) noexcept {
  line("stack").word(part).index(static_cast<int>(stack_used_bytes())).print();
}

#if DIPOLE_EMBEDDED_COUNT
// scripts/embedded counts the instructions executed between consecutive calls.
extern "C" __attribute__((noinline, used)) void count_mark() { asm volatile("" ::: "memory"); }
volatile float sink_f;
volatile double sink_d;
#endif

#if DIPOLE_EMBEDDED_COUNT && PART_SH_MODEL
// The counted SH evaluations go through these, as an application's calls would: out of line
// and opaque to the optimiser (noipa: no inlining, no cloning with the caller's constants).
// Inlined into this program's loops, where the degree and the model's address are compile-time
// constants, GCC gives ~27% fewer instructions (IGRF-14 field_E at degree 13, -O2: 2287 in an
// IGRF-only image against 3127 here), and the counts would depend on which parts an image has.
__attribute__((noipa)) dipole::Vector3<float> counted_field_E(
    const dipole::igrf_model<float>& m, const dipole::Vector3<float>& r) noexcept {
  return m.field_E(r);
}
__attribute__((noipa)) dipole::field_and_gradient<float> counted_field_and_gradient_E(
    const dipole::igrf_derivative_model<float>& m, const dipole::Vector3<float>& r) noexcept {
  return m.field_and_gradient_E(r);
}
#endif

#if PART_DIPOLE
// The orbit-frame dipole of the report's case (n = 20) and its unit vector, in float.
__attribute__((noinline)) void run_dipole() noexcept {
  const dipole::orbit_field_model<float> model(dipole::report_case<float>());
#if DIPOLE_EMBEDDED_COUNT
  const float t = opaque(c::dipole_time_s(123));
  count_mark();
  const dipole::Vector3<float> H = model.field_O(t);
  count_mark();
  const dipole::Vector3<float> u = dipole::unit_vector(H);
  count_mark();
  sink_f = H[0] + u[0];
#else
  for (int k = 0; k < c::dipole_samples; ++k) {
    const dipole::Vector3<float> H = model.field_O(opaque(c::dipole_time_s(k)));
    const dipole::Vector3<float> u = dipole::unit_vector(H);
    line("dipole")
        .index(k)
        .value(H[0])
        .value(H[1])
        .value(H[2])
        .value(u[0])
        .value(u[1])
        .value(u[2])
        .print();
  }
#endif
}
#endif

#if PART_SH_MODEL
// The one float spherical-harmonic model every SH part rebuilds in turn (IGRF, the flight set,
// WMM2025, the gradient), so an image with several of them holds one. A function-local
// static, in .bss: a namespace-scope igrf_model would need a static initialiser (its default
// constructor, which fills NaN, is not constexpr), which startup.cpp refuses.
dipole::igrf_model<float>& float_model() noexcept {
  static dipole::igrf_model<float> model;
  return model;
}

// A field model in float at one epoch, at each of the given degrees, at every point,
// Earth-fixed components [T]: IGRF-14 (full table or flight set) or WMM2025.
template <std::size_t NumDegrees>
__attribute__((noinline)) bool run_sh_field(const dipole::igrf_coefficient_set& set, float year_f,
                                            const int (&degrees)[NumDegrees],
                                            const char* tag) noexcept {
  dipole::igrf_model<float>& igrf = float_model();
  for (int d : degrees) {
#if DIPOLE_EMBEDDED_COUNT
    const float year = opaque(year_f);
    count_mark();
    const dipole::igrf_status st = igrf.rebuild(year, d, set);
    count_mark();
    const c::point& q = c::igrf_points[6];
    const dipole::Vector3<float> B =
        counted_field_E(igrf, dipole::Vector3<float>(opaque(q.x), opaque(q.y), opaque(q.z)));
    count_mark();
    sink_f = B[0];
    if (!st.ok()) {
      line("FAIL").word(tag).word("rebuild").index(d).print();
      return false;
    }
#else
    const dipole::igrf_status st = igrf.rebuild(opaque(year_f), d, set);
    if (!st.ok()) {
      line("FAIL").word(tag).word("rebuild").index(d).print();
      return false;
    }
    for (int k = 0; k < c::num_igrf_points; ++k) {
      const c::point& q = c::igrf_points[k];
      const dipole::Vector3<float> B =
          igrf.field_E(dipole::Vector3<float>(opaque(q.x), opaque(q.y), opaque(q.z)));
      line(tag).index(d).index(k).value(B[0]).value(B[1]).value(B[2]).print();
    }
#endif
  }
  return true;
}
#endif

#if PART_GRADIENT
// IGRF-14's field and analytic gradient G = dB/dr [T/m] in float at degree 13, at every point:
// one line per point, B_E then G_E row by row. The count image times field_E and
// field_and_gradient_E at the same point, for their ratio.
__attribute__((noinline)) bool run_gradient() noexcept {
  // The gradient's weights live beside the field model (dipole/igrf_derivatives.hpp): a
  // function-local static for the same reason as float_model().
  static dipole::igrf_derivative_model<float> igrf;
  const dipole::igrf_status st =
      igrf.rebuild(opaque(c::igrf_year), c::gradient_degree, dipole::igrf14, {false, true});
  if (!st.ok() || !igrf.has_gradient()) {
    line("FAIL").word("gradient").word("rebuild").print();
    return false;
  }
#if DIPOLE_EMBEDDED_COUNT
  const c::point& q = c::igrf_points[6];
  const dipole::Vector3<float> r(opaque(q.x), opaque(q.y), opaque(q.z));
  count_mark();
  const dipole::Vector3<float> B = counted_field_E(igrf.model(), r);
  count_mark();
  const dipole::field_and_gradient<float> fg = counted_field_and_gradient_E(igrf, r);
  count_mark();
  sink_f = B[0] + fg.G_E(0, 0);
#else
  for (int k = 0; k < c::num_igrf_points; ++k) {
    const c::point& q = c::igrf_points[k];
    const dipole::field_and_gradient<float> fg =
        igrf.field_and_gradient_E(dipole::Vector3<float>(opaque(q.x), opaque(q.y), opaque(q.z)));
    line out("gradient");
    out.index(c::gradient_degree).index(k);
    for (int i = 0; i < 3; ++i) out.value(fg.B_E[i]);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) out.value(fg.G_E(i, j));
    out.print();
  }
#endif
  return true;
}
#endif

#if PART_SGP4
// SGP4/SDP4 in double: parse, initialise, propagate; TEME position [m] and velocity [m/s].
__attribute__((noinline)) bool run_sgp4() noexcept {
  for (int s = 0; s < c::num_sgp4_sets; ++s) {
#if DIPOLE_EMBEDDED_COUNT
    count_mark();
#endif
    dipole::tle t;
    const dipole::tle_error e =
        dipole::parse_tle(opaque(c::sgp4_sets[s].line1), opaque(c::sgp4_sets[s].line2), t);
    const dipole::sgp4 sat(t);
#if DIPOLE_EMBEDDED_COUNT
    count_mark();
    const dipole::sgp4_result r = sat.propagate_minutes(opaque(c::sgp4_minutes[5]));
    count_mark();
    sink_d = r.value.position_m[0];
    if (!e.ok()) return false;
#else
    if (!e.ok()) {
      line("FAIL").word("tle").index(s).print();
      return false;
    }
    for (int k = 0; k < c::num_sgp4_minutes; ++k) {
      const dipole::sgp4_result r = sat.propagate_minutes(opaque(c::sgp4_minutes[k]));
      if (!r.ok()) {
        line("FAIL").word("sgp4").index(s).index(k).print();
        return false;
      }
      const auto& p = r.value.position_m;
      const auto& v = r.value.velocity_m_s;
      line("sgp4")
          .index(s)
          .index(k)
          .value(p[0])
          .value(p[1])
          .value(p[2])
          .value(v[0])
          .value(v[1])
          .value(v[2])
          .print();
    }
#endif
  }
  return true;
}
#endif

#if DIPOLE_EMBEDDED_PARTS == PARTS_ALL && !DIPOLE_EMBEDDED_COUNT
// What the C library's fma does (C99 7.12.13.1: x y + z rounded once). 1 - 2^-60 rounds to 1,
// so a fused fma gives -2^-60 and a*b + c gives 0. random.hpp relies on a fused std::fma in
// double for its platform-independent bytes; the float one is the FPU's VFMA.F32.
void probe_fma() noexcept {
  const double a = opaque(1.0 + 0x1p-30), b = opaque(1.0 - 0x1p-30), cc = opaque(-1.0);
  const double r = std::fma(a, b, cc);
  line("probe").word("fma_double").word(r == -0x1p-60 ? "fused" : "not_fused").print();
  const float af = opaque(1.0f + 0x1p-12f), bf = opaque(1.0f - 0x1p-12f), cf = opaque(-1.0f);
  const float rf = std::fma(af, bf, cf);
  line("probe").word("fma_float").word(rf == -0x1p-24f ? "fused" : "not_fused").print();
}
#endif

#if PART_MAGNETOMETER
// The float magnetometer, ideal and noisy, over the samples of the cases; and the first
// standard normals of its white-noise stream (random.hpp, double), whose bytes random.hpp
// promises to be the same on every IEEE-754 platform.
__attribute__((noinline)) bool run_magnetometer() noexcept {
  for (int noisy = 0; noisy < 2; ++noisy) {
    const auto built = dipole::make_magnetometer<float>(
        c::magnetometer_case<dipole::magnetometer_params<float>>(noisy != 0));
    if (!built.ok()) {
      line("FAIL").word("magnetometer").index(noisy).print();
      return false;
    }
    const dipole::magnetometer<float>& sensor = built.value;
    dipole::magnetometer_drift drift = sensor.drift_start();
    for (int k = 0; k < c::magnetometer_samples; ++k) {
      const c::field_sample f = c::magnetometer_field_T(k);
#if DIPOLE_EMBEDDED_COUNT
      if (noisy == 1 && k == 1) count_mark();
#endif
      const dipole::Vector3<float> m =
          sensor.measure_S(dipole::Vector3<float>(opaque(f.x), opaque(f.y), opaque(f.z)), drift);
      sensor.advance(drift);
#if DIPOLE_EMBEDDED_COUNT
      if (noisy == 1 && k == 1) count_mark();
      sink_f = m[0];
#else
      line(noisy ? "mag_noisy" : "mag_ideal").index(k).value(m[0]).value(m[1]).value(m[2]).print();
#endif
    }
  }
#if !DIPOLE_EMBEDDED_COUNT
  for (int k = 0; k < c::magnetometer_samples; ++k) {
    const double z = dipole::standard_normal(20261216u, 0, static_cast<std::uint64_t>(k), 0);
    line("normal").index(k).value(z).print();
  }
#endif
  return true;
}
#endif

}  // namespace

extern "C" int embedded_main() {
  bool ok = true;
#if DIPOLE_EMBEDDED_COUNT
  count_mark();  // two marks in a row: the cost of a mark itself
  count_mark();
#endif
  paint_stack();
  report_stack("none");
#if PART_DIPOLE
  paint_stack();
  run_dipole();
  report_stack("dipole");
#endif
#if PART_IGRF
  paint_stack();
  ok = run_sh_field(dipole::igrf14, c::igrf_year, c::igrf_degrees, "igrf") && ok;
  report_stack("igrf");
#endif
#if PART_IGRF_FLIGHT
  paint_stack();
  ok = run_sh_field(c::igrf14_flight, c::igrf_year, c::igrf_degrees, "igrf_flight") && ok;
  report_stack("igrf_flight");
#endif
#if PART_SGP4
  paint_stack();
  ok = run_sgp4() && ok;
  report_stack("sgp4");
#endif
#if PART_MAGNETOMETER
  paint_stack();
  ok = run_magnetometer() && ok;
  report_stack("magnetometer");
#endif
#if PART_WMM
  paint_stack();
  ok = run_sh_field(dipole::wmm2025, c::wmm_year, c::wmm_degrees, "wmm") && ok;
  report_stack("wmm");
#endif
#if PART_GRADIENT
  paint_stack();
  ok = run_gradient() && ok;
  report_stack("gradient");
#endif
#if DIPOLE_EMBEDDED_PARTS == PARTS_ALL && !DIPOLE_EMBEDDED_COUNT
  probe_fma();
#endif
  line(ok ? "done" : "FAIL").print();
  return ok ? 0 : 1;
}
