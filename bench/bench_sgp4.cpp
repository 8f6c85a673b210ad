// SGP4/SDP4: time per propagation for a near-Earth set (ISS) and deep-space sets (Molniya 1-36,
// 12-h resonance; ITALSAT 2, 24-h resonance), at times spread over one day from the epoch (the
// resonance integrator's cost grows with the time from epoch: one step per 720 min). The
// initialisation (parsing and the derived constants) is measured apart. Last, the whole chain
// dipole-track --tle runs per sample: SGP4 -> TEME -> ITRF (GMST82) -> IGRF-14 at degree 13.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdlib>
#include <memory>

#include "dipole/igrf_series.hpp"
#include "dipole/sgp4.hpp"
#include "dipole/tle.hpp"
#include "dipole/trajectory_field.hpp"
#include "dipole/trajectory_models.hpp"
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
    const dipole::sgp4_result r = sat.propagate_minutes(t);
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

// The chain per sample, at the 256 times over a day from the epoch: the UTC Julian date, the
// time since epoch, SGP4, then field_along_trajectory from the TEME state (TT, UT1, the decimal
// year, GMST82 and polar motion to ITRF, geodetic coordinates, IGRF-14 at degree 13, ITRF
// components): what dipole-track --tle does for a row, less the formatting.
void chain(benchmark::State& state, const tle_lines& lines, const char* vs) {
  const dipole::tle t = parsed(lines);
  const dipole::sgp4 sat(t);
  const auto series = std::make_unique<dipole::igrf_series<double>>(13);  // 250 KB: heap
  const dipole::trajectory_igrf_model<double> igrf(*series);
  const dipole::earth_orientation_inputs eo{0.1, {1e-6, 2e-6}};
  int k = 0;
  for (auto _ : state) {
    const double minutes = dipole::bench::minutes_at(k);
    const dipole::julian_date utc{t.epoch_jd_day, t.epoch_day_fraction + minutes / 1440.0};
    const dipole::sgp4_result s = sat.propagate_s(dipole::seconds_since_epoch(t, utc));
    const dipole::trajectory_field_sample<double> f = dipole::field_along_trajectory(
        igrf, utc, s.value.position_m, s.value.velocity_m_s, dipole::state_frame::teme,
        dipole::field_frame::itrf, false, eo);
    benchmark::DoNotOptimize(f);
    if (++k == dipole::bench::num_times) k = 0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  if (*vs != '\0') state.SetLabel(vs);
}

// The same chain by hand with the IGRF-14 coefficients interpolated once (at the epoch) instead
// of at every sample's decimal year (their secular change over a day is ~0.05 nT), and without
// the geodetic coordinates: SGP4, GMST82 and polar motion (teme_frame_at), the degree-13 sum.
// The gap to `chain` is the series' field_E at the sample's year (one recursion weighing two
// folded columns, ~1.6 syntheses), the time scales of the sample (TT, UT1 and the decimal year
// from one split of the UTC date) and the geodetic coordinates (dipole-track's lat/lon/alt).
void chain_coefficients_once(benchmark::State& state, const tle_lines& lines, const char* vs) {
  const dipole::tle t = parsed(lines);
  const dipole::sgp4 sat(t);
  const auto series = std::make_unique<dipole::igrf_series<double>>(13);
  const dipole::sample_instant at_epoch = dipole::instant_from_utc(t.epoch_utc(), {0.1, {}});
  dipole::igrf_model<double> model;
  series->model_at(at_epoch.decimal_year, model);
  const dipole::polar_motion pm{1e-6, 2e-6};
  int k = 0;
  for (auto _ : state) {
    const double days = dipole::bench::minutes_at(k) / 1440.0;
    const dipole::julian_date tt{at_epoch.tt.jd1, at_epoch.tt.jd2 + days};
    const dipole::julian_date ut1{at_epoch.ut1.jd1, at_epoch.ut1.jd2 + days};
    const dipole::sgp4_result s = sat.propagate_s(days * 86400.0);
    const dipole::earth_frame<double> tf = dipole::teme_frame_at<double>(tt, ut1, pm);
    const dipole::Vector3<double> B = model.field_E(tf.position_itrf(s.value.position_m));
    benchmark::DoNotOptimize(B);
    if (++k == dipole::bench::num_times) k = 0;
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
  benchmark::RegisterBenchmark("sgp4/chain_tle_teme_itrf_igrf13_iss", chain, iss,
                               "vs=sgp4/near_earth_iss");
  benchmark::RegisterBenchmark("sgp4/chain_igrf13_coefficients_once_iss", chain_coefficients_once,
                               iss, "vs=sgp4/near_earth_iss,sgp4/chain_tle_teme_itrf_igrf13_iss");
  return true;
}();

}  // namespace
