// Figures 1 and 2: the scalar path against a straightforward loop, and the batch path against
// the scalar one, per sample, for the report's run (54000 samples) and for 1e7 samples.
//
// Every benchmark writes the three field components of every sample to memory (the arrays of
// the report's run, or a 256-sample block handed to a sink that lets them escape), so no path
// can skip work the others do. Each is labelled with the baselines its ratio is taken against.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dipole/dipole.hpp"

namespace {
using namespace dipole;

constexpr std::size_t report_n = static_cast<std::size_t>(constants::report_samples);
constexpr std::size_t long_n = 10'000'000;

template <class S>
S report_dt() {
  return scalar_cast<S>(constants::report_dt_s);
}

template <class S>
struct soa {
  std::vector<S> x, y, z;
  explicit soa(std::size_t n) : x(n), y(n), z(n) {}
};

// The baseline: the report's loop written plainly. Invariants hoisted by hand as any C++
// programmer would, but four sin/cos calls per sample, t = k dt; the report's phase (u0 = 0,
// delta = 0), the corrected eqs. (1)-(3).
template <class S>
void straightforward(const orbit_params<S>& p, S dt, std::size_t n, S* hx, S* hy, S* hz) {
  const S r3 = p.radius_m * p.radius_m * p.radius_m;
  const S K = p.moment_Wbm / r3, w0 = std::sqrt(p.mu_m3_s2 / r3), we = p.earth_rate_rad_s;
  const S ce = std::cos(p.tilt_rad), se = std::sin(p.tilt_rad);
  const S ci = std::cos(p.inclination_rad), si = std::sin(p.inclination_rad);
  for (std::size_t k = 0; k < n; ++k) {
    const S t = static_cast<S>(k) * dt;
    const S cu = std::cos(w0 * t), su = std::sin(w0 * t);
    const S cE = std::cos(we * t), sE = std::sin(we * t);
    const S A = ce * si - se * ci * cE;
    hx[k] = K * (cu * A - su * se * sE);
    hy[k] = -K * (ce * ci + se * si * cE);
    hz[k] = S(2) * K * (su * A + cu * se * sE);
  }
}

template <class S>
void set_items(benchmark::State& state, std::size_t n) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(n));
}

// --- Figure 1: per sample, the report's run ----------------------------------------------

template <class S>
void baseline_straightforward(benchmark::State& state) {
  const orbit_params<S> p = report_case<S>();
  soa<S> H(report_n);
  for (auto _ : state) {
    straightforward(p, report_dt<S>(), report_n, H.x.data(), H.y.data(), H.z.data());
    benchmark::DoNotOptimize(H.x.data());
    benchmark::ClobberMemory();
  }
  set_items<S>(state, report_n);
}

template <class S>
void scalar_field_O(benchmark::State& state) {
  const orbit_field_model<S> m(report_case<S>());
  const S dt = report_dt<S>();
  soa<S> H(report_n);
  for (auto _ : state) {
    for (std::size_t k = 0; k < report_n; ++k) {
      const Vector3<S> h = m.field_O(static_cast<S>(k) * dt);
      H.x[k] = h[0], H.y[k] = h[1], H.z[k] = h[2];
    }
    benchmark::DoNotOptimize(H.x.data());
    benchmark::ClobberMemory();
  }
  set_items<S>(state, report_n);
}

template <class S>
void scalar_field_O_unit(benchmark::State& state) {
  const orbit_field_model<S> m(report_case<S>());
  const S dt = report_dt<S>();
  soa<S> H(report_n), U(report_n);
  for (auto _ : state) {
    for (std::size_t k = 0; k < report_n; ++k) {
      const Vector3<S> h = m.field_O(static_cast<S>(k) * dt);
      const Vector3<S> u = unit_vector(h);
      H.x[k] = h[0], H.y[k] = h[1], H.z[k] = h[2];
      U.x[k] = u[0], U.y[k] = u[1], U.z[k] = u[2];
    }
    benchmark::DoNotOptimize(H.x.data());
    benchmark::DoNotOptimize(U.x.data());
    benchmark::ClobberMemory();
  }
  set_items<S>(state, report_n);
}

// --- Figure 2: the batch path -------------------------------------------------------------

// The batch object (its table: 4 x 256 sin/cos) is built inside the timed loop, so the figure
// is what one call for the whole run costs.
template <class S>
void batch_fill(benchmark::State& state) {
  const orbit_params<S> p = report_case<S>();
  soa<S> H(report_n);
  field_columns<S> out;
  out.Hx_T = H.x.data(), out.Hy_T = H.y.data(), out.Hz_T = H.z.data();
  for (auto _ : state) {
    const orbit_field_batch<S> b(p, S(0), report_dt<S>());
    b.fill(0, report_n, out);
    benchmark::DoNotOptimize(H.x.data());
    benchmark::ClobberMemory();
  }
  set_items<S>(state, report_n);
}

template <class S>
void batch_fill_unit(benchmark::State& state) {
  const orbit_params<S> p = report_case<S>();
  soa<S> H(report_n), U(report_n);
  field_columns<S> out;
  out.Hx_T = H.x.data(), out.Hy_T = H.y.data(), out.Hz_T = H.z.data();
  out.ux = U.x.data(), out.uy = U.y.data(), out.uz = U.z.data();
  for (auto _ : state) {
    const orbit_field_batch<S> b(p, S(0), report_dt<S>());
    b.fill(0, report_n, out);
    benchmark::DoNotOptimize(H.x.data());
    benchmark::DoNotOptimize(U.x.data());
    benchmark::ClobberMemory();
  }
  set_items<S>(state, report_n);
}

// The 256-sample blocks escape to the caller, as a CSV writer or a filter would read them.
template <class S>
void consume(const field_block<S>& blk) {
  benchmark::DoNotOptimize(blk.Hx_T);
  benchmark::DoNotOptimize(blk.Hy_T);
  benchmark::DoNotOptimize(blk.Hz_T);
  benchmark::ClobberMemory();
}

template <class S>
void scalar_stream_long(benchmark::State& state) {
  const orbit_field_model<S> m(report_case<S>());
  const S dt = report_dt<S>();
  constexpr std::size_t B = orbit_field_batch<S>::block_size;
  S hx[B], hy[B], hz[B];
  for (auto _ : state) {
    for (std::size_t k0 = 0; k0 < long_n; k0 += B) {
      const std::size_t n = std::min(B, long_n - k0);
      for (std::size_t j = 0; j < n; ++j) {
        const Vector3<S> h = m.field_O(static_cast<S>(k0 + j) * dt);
        hx[j] = h[0], hy[j] = h[1], hz[j] = h[2];
      }
      const field_block<S> blk{std::int64_t(k0), n,       nullptr, hx,      hy,      hz,
                               nullptr,          nullptr, nullptr, nullptr, nullptr, nullptr};
      consume(blk);
    }
  }
  set_items<S>(state, long_n);
}

template <class S>
void batch_stream_long(benchmark::State& state) {
  const orbit_params<S> p = report_case<S>();
  for (auto _ : state) {
    const orbit_field_batch<S> b(p, S(0), report_dt<S>());
    b.stream(0, long_n, batch_output::field, [](const field_block<S>& blk) { consume(blk); });
  }
  set_items<S>(state, long_n);
}

}  // namespace

// Each label names the baselines of the benchmark's ratios (bench/run reads "vs=").
#define DIPOLE_LABELLED(fn, type, name, vs)               \
  static void bm_##fn##_##type(benchmark::State& state) { \
    fn<type>(state);                                      \
    state.SetLabel(vs);                                   \
  }                                                       \
  BENCHMARK(bm_##fn##_##type)->Name(name)->Unit(benchmark::kMicrosecond)

DIPOLE_LABELLED(baseline_straightforward, double, "field/straightforward/double/54000", "");
DIPOLE_LABELLED(scalar_field_O, double, "field/scalar/double/54000",
                "vs=field/straightforward/double/54000");
DIPOLE_LABELLED(batch_fill, double, "field/batch/double/54000",
                "vs=field/scalar/double/54000,field/straightforward/double/54000");
DIPOLE_LABELLED(scalar_field_O_unit, double, "field+unit/scalar/double/54000", "");
DIPOLE_LABELLED(batch_fill_unit, double, "field+unit/batch/double/54000",
                "vs=field+unit/scalar/double/54000");
DIPOLE_LABELLED(scalar_stream_long, double, "field/scalar/double/1e7", "");
DIPOLE_LABELLED(batch_stream_long, double, "field/batch/double/1e7", "vs=field/scalar/double/1e7");

DIPOLE_LABELLED(baseline_straightforward, float, "field/straightforward/float/54000", "");
DIPOLE_LABELLED(scalar_field_O, float, "field/scalar/float/54000",
                "vs=field/straightforward/float/54000");
DIPOLE_LABELLED(batch_fill, float, "field/batch/float/54000",
                "vs=field/scalar/float/54000,field/straightforward/float/54000");
DIPOLE_LABELLED(scalar_field_O_unit, float, "field+unit/scalar/float/54000", "");
DIPOLE_LABELLED(batch_fill_unit, float, "field+unit/batch/float/54000",
                "vs=field+unit/scalar/float/54000");
DIPOLE_LABELLED(scalar_stream_long, float, "field/scalar/float/1e7", "");
DIPOLE_LABELLED(batch_stream_long, float, "field/batch/float/1e7", "vs=field/scalar/float/1e7");
