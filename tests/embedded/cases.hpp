#pragma once
// The inputs of the embedded proof, shared by the target program (main.cpp, float models and
// SGP4 in double on the Cortex-M4F) and the host's check (compare.cpp, the same cases in
// double). Every input is exact in float, so both sides start from the same numbers and only
// the arithmetic differs.

namespace embedded_cases {

/// The report's run is 54000 samples 0.1 s apart; every 180th of them: t = 0, 18, ..., 5382 s.
inline constexpr int dipole_samples = 300;
constexpr float dipole_time_s(int k) noexcept { return 18.0f * static_cast<float>(k); }

/// One IGRF-14 epoch (after 2025.0: the secular variation applies), at degree 13 and truncated.
inline constexpr float igrf_year = 2026.0f;
inline constexpr int igrf_degrees[] = {13, 6};

/// Earth-fixed points [m], integers below 2^24 (exact in float): both poles at the surface
/// (a = 6371.2 km) and at LEO, the equator, and points in every octant from 0.9 a to 1.3 a.
struct point {
  float x, y, z;
};
inline constexpr point igrf_points[] = {
    {0.0f, 0.0f, 6371200.0f},
    {0.0f, 0.0f, -6371200.0f},
    {0.0f, 0.0f, 6871200.0f},
    {0.0f, 0.0f, -6871200.0f},
    {6371200.0f, 0.0f, 0.0f},
    {0.0f, -6771200.0f, 0.0f},
    {4000000.0f, -3000000.0f, 5000000.0f},
    {-2500000.0f, 5500000.0f, -3500000.0f},
    {6000000.0f, 3000000.0f, 2000000.0f},
    {-4500000.0f, -4500000.0f, 1000000.0f},
    {1234567.0f, 2345678.0f, -6012345.0f},
    {-5800000.0f, 1000000.0f, 4200000.0f},
    {3100000.0f, -7200000.0f, -1500000.0f},
    {-700000.0f, -900000.0f, 5700000.0f},
};
inline constexpr int num_igrf_points = sizeof(igrf_points) / sizeof(igrf_points[0]);

/// SGP4: a near-Earth set (ISS) and a deep-space one (Molniya 1-36, 12-h resonance), from
/// Vallado's verification set, at these minutes from the epoch.
struct tle_lines {
  const char* line1;
  const char* line2;
};
inline constexpr tle_lines sgp4_sets[] = {
    {"1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927",
     "2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537"},
    {"1 09880U 77021A   06176.56157475  .00000421  00000-0  10000-3 0  9814",
     "2 09880  64.5968 349.3786 7069051 270.0229  16.3320  2.00813614112380"}};
inline constexpr double sgp4_minutes[] = {-1440.0, 0.0, 90.0, 360.0, 720.0, 1440.0, 2880.0};
inline constexpr int num_sgp4_sets = 2;
inline constexpr int num_sgp4_minutes = sizeof(sgp4_minutes) / sizeof(sgp4_minutes[0]);

}  // namespace embedded_cases
