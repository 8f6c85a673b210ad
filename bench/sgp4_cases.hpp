#pragma once
// The element sets of the SGP4 benchmarks, shared by bench_sgp4.cpp and sgp4_states.cpp (which
// prints their states for bench/sgp4_vs_wheel.py): a near-Earth set (ISS) and deep-space sets
// (Molniya 1-36, 12-h resonance; ITALSAT 2, 24-h resonance), from Vallado's verification set.

namespace dipole::bench {

struct tle_lines {
  const char* name;
  const char* line1;
  const char* line2;
};

inline constexpr tle_lines iss = {
    "near_earth_iss", "1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927",
    "2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537"};
inline constexpr tle_lines molniya = {
    "deep_space_molniya_12h",
    "1 09880U 77021A   06176.56157475  .00000421  00000-0  10000-3 0  9814",
    "2 09880  64.5968 349.3786 7069051 270.0229  16.3320  2.00813614112380"};
inline constexpr tle_lines italsat = {
    "deep_space_geo_24h", "1 24208U 96044A   06177.04061740 -.00000094  00000-0  10000-3 0  1600",
    "2 24208   3.8536  80.0121 0026640 311.0977  48.3000  1.00778054 36119"};

inline constexpr tle_lines all_cases[] = {iss, molniya, italsat};

/// The benchmark's times: 256 offsets cycling over one day from the epoch [min].
inline constexpr int num_times = 256;
constexpr double minutes_at(int k) noexcept { return 1440.0 / num_times * k; }

}  // namespace dipole::bench
