#pragma once
// The inputs of the embedded proof, shared by the target program (main.cpp, float models and
// SGP4 in double on the Cortex-M4F) and the host's check (compare.cpp, the same cases in
// double). Every input is exact in float, so both sides start from the same numbers and only
// the arithmetic differs.
#include <type_traits>

namespace embedded_cases {

/// The report's run is 54000 samples 0.1 s apart; every 180th of them: t = 0, 18, ..., 5382 s.
inline constexpr int dipole_samples = 300;
constexpr float dipole_time_s(int k) noexcept { return 18.0f * static_cast<float>(k); }

/// One IGRF-14 epoch (after 2025.0: the secular variation applies), at degree 13 and truncated.
inline constexpr float igrf_year = 2026.0f;
inline constexpr int igrf_degrees[] = {13, 6};

/// WMM2025 (one epoch, 2025.0, and its SV) halfway through its span, at its full degree 12 and
/// truncated at 6; the analytic gradient of IGRF-14 at degree 13, at igrf_year. Same points.
inline constexpr float wmm_year = 2027.5f;
inline constexpr int wmm_degrees[] = {12, 6};
inline constexpr int gradient_degree = 13;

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

namespace embedded_cases {

/// The magnetometer (dipole/magnetometer.hpp) in float: a sensor with mounting, scale and
/// misalignment, bias, 13-bit-like quantisation (15 nT LSB) and saturation at +-80 uT; once
/// without noise ("ideal": no double arithmetic after the build) and once with white noise and
/// a Gauss-Markov drift (the noise comes from random.hpp's double normals). 64 samples at
/// 10 Hz of a field turning in body axes.
inline constexpr int magnetometer_samples = 64;
struct field_sample {
  float x, y, z;
};
constexpr field_sample magnetometer_field_T(int k) noexcept {
  // Exact in float: multiples of 2^-30 T (~0.93 nT) of modest size.
  const float u = 0x1p-30f;
  return {u * static_cast<float>(20000 - 311 * k), u * static_cast<float>(-15000 + 577 * k),
          u * static_cast<float>(37000 - 97 * k)};
}

/// The sensor's parameters, for float and double alike (every value exact in float).
template <class Params>
Params magnetometer_case(bool noisy) noexcept {
  using S = typename std::decay_t<decltype(Params{}.mount_qw)>;
  Params p;
  p.matrix << S(1.0078125), S(0.0009765625), S(-0.001953125), S(0.00048828125), S(0.994140625),
      S(0.0029296875), S(-0.0009765625), S(0.001953125), S(1.00390625);
  p.mount_qw = S(0.6);  // a 106-degree turn about x: |q| = 1 within float's rounding
  p.mount_qx = S(0.8);
  p.bias_T << S(0x1p-24), S(-0x1p-25), S(0x1p-26);  // 60, -30, 15 nT
  p.sample_rate_Hz = S(10);
  p.lsb_T = S(0x1p-26);  // ~15 nT
  p.range_T = S(80e-6);
  if (noisy) {
    p.noise_density_T_rtHz = S(0x1p-27);  // ~7.5 nT/sqrt(Hz)
    p.drift_sigma_T = S(0x1p-25);         // ~30 nT
    p.drift_tau_s = S(600);
  }
  p.seed = 20261216u;
  return p;
}

}  // namespace embedded_cases
