// SGP4/SDP4: time per propagation for a near-Earth set (ISS) and deep-space sets (Molniya 1-36,
// 12-h resonance; ITALSAT 2, 24-h resonance), at times spread over one day from the epoch (the
// resonance integrator's cost grows with the time from epoch: one step per 720 min). The
// initialisation (parsing and the derived constants) is measured apart.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdlib>

#include "dipole/sgp4.hpp"
#include "dipole/tle.hpp"
#include "sgp4_cases.hpp"

namespace {

using dipole::bench::iss;
using dipole::bench::italsat;
using dipole::bench::molniya;
using dipole::bench::tle_lines;

dipole::tle parsed(const tle_lines& l) {
  dipole::tle t;
  if (!dipole::parse_tle(l.line1, l.line2, t).ok()) std::abort();
  return t;
}

// One propagation per item, at the 256 times of sgp4_cases.hpp, cycling over [0, 1440) min. `vs`
// labels the baseline bench/run takes the ratio against (empty: none).
void propagate(benchmark::State& state, const tle_lines& lines, const char* vs) {
  const dipole::sgp4 sat(parsed(lines));
  int k = 0;
  double t = 0.0;
  for (auto _ : state) {
    const dipole::sgp4_result r = sat.propagate(t);
    benchmark::DoNotOptimize(r);
    if (++k == dipole::bench::num_times) k = 0;
    t = dipole::bench::minutes_at(k);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  if (*vs != '\0') state.SetLabel(vs);
}

// Parsing and initialisation, per element set.
void init(benchmark::State& state, const tle_lines& lines, const char* vs) {
  for (auto _ : state) {
    dipole::tle t;
    const dipole::tle_error e = dipole::parse_tle(lines.line1, lines.line2, t);
    benchmark::DoNotOptimize(e);
    const dipole::sgp4 sat(t);
    benchmark::DoNotOptimize(sat);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  if (*vs != '\0') state.SetLabel(vs);
}

[[maybe_unused]] const bool registered = [] {
  benchmark::RegisterBenchmark("sgp4/near_earth_iss", propagate, iss, "");
  benchmark::RegisterBenchmark("sgp4/deep_space_molniya_12h", propagate, molniya,
                               "vs=sgp4/near_earth_iss");
  benchmark::RegisterBenchmark("sgp4/deep_space_geo_24h", propagate, italsat,
                               "vs=sgp4/near_earth_iss");
  benchmark::RegisterBenchmark("sgp4/init_near_earth_iss", init, iss, "");
  benchmark::RegisterBenchmark("sgp4/init_deep_space_molniya", init, molniya,
                               "vs=sgp4/init_near_earth_iss");
  return true;
}();

}  // namespace
