// SGP4/SDP4: time per propagation for a near-Earth set (ISS) and deep-space sets (Molniya 1-36,
// 12-h resonance; ITALSAT 2, 24-h resonance), at times spread over one day from the epoch (the
// resonance integrator's cost grows with the time from epoch: one step per 720 min). The
// initialisation (parsing and the derived constants) is measured apart.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdlib>

#include "dipole/sgp4.hpp"
#include "dipole/tle.hpp"

namespace {

struct tle_lines {
  const char* line1;
  const char* line2;
};

constexpr tle_lines iss = {"1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927",
                           "2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537"};
constexpr tle_lines molniya = {
    "1 09880U 77021A   06176.56157475  .00000421  00000-0  10000-3 0  9814",
    "2 09880  64.5968 349.3786 7069051 270.0229  16.3320  2.00813614112380"};
constexpr tle_lines italsat = {
    "1 24208U 96044A   06177.04061740 -.00000094  00000-0  10000-3 0  1600",
    "2 24208   3.8536  80.0121 0026640 311.0977  48.3000  1.00778054 36119"};

dipole::tle parsed(const tle_lines& l) {
  dipole::tle t;
  if (!dipole::parse_tle(l.line1, l.line2, t).ok()) std::abort();
  return t;
}

// One propagation per item, at 256 times cycling over [0, 1440) min. `vs` labels the baseline
// bench/run takes the ratio against (empty: none).
void propagate(benchmark::State& state, const tle_lines& lines, const char* vs) {
  const dipole::sgp4 sat(parsed(lines));
  double t = 0.0;
  for (auto _ : state) {
    const dipole::sgp4_result r = sat.propagate_minutes(t);
    benchmark::DoNotOptimize(r);
    t += 1440.0 / 256.0;
    if (t >= 1440.0) t = 0.0;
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
