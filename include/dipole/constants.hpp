#pragma once
// Named physical constants, each with its unit and source. Sets are named after their source
// so that an update adds a name instead of silently changing a number.

namespace dipole::constants {

/// pi, to long double precision; narrowed by the caller to its scalar type.
inline constexpr long double pi = 3.141592653589793238462643383279502884L;

/// Tesla per nanotesla [T/nT]. Gauss coefficients come in nT and the API is in tesla: every
/// nT -> T step uses this one constant (docs/style.md, "Named sets").
inline constexpr long double tesla_per_nanotesla = 1e-9L;
/// Nanotesla per tesla [nT/T], for output in nT (dipole-field).
inline constexpr long double nanotesla_per_tesla = 1e9L;

// Stored as long double literals so that each scalar type gets the correctly rounded value.
// --- The report's constants (seed report, section 1, and its MATLAB listing, lines 5-10) ---

/// Earth's equatorial radius used by the report to build r0 [m] (report: "6378.14").
inline constexpr long double report_earth_radius_m = 6378140.0L;
/// Orbit altitude of the report's case n = 0 above report_earth_radius_m [m] (report: "500").
inline constexpr long double report_base_altitude_m = 500000.0L;
/// Altitude added per unit of the student number n [m] (report: "2 x n" km).
inline constexpr long double report_altitude_per_n_m = 2000.0L;
/// Inclination of the report's case n = 0 [deg] (report: "80").
inline constexpr long double report_base_inclination_deg = 80.0L;
/// Inclination added per unit of the student number n [deg] (report: "0.5 x n").
inline constexpr long double report_inclination_per_n_deg = 0.5L;
/// Earth's magnetic dipole moment Me = mu0 m / 4 pi [Wb m = T m^3] (report; Wertz 1978 era value).
inline constexpr long double report_moment_Wbm = 7.943e15L;
/// Earth's gravitational parameter mu [m^3/s^2] (report: "3.98601 x 10^14").
inline constexpr long double report_mu_m3_s2 = 3.98601e14L;
/// Earth's rotation rate we [rad/s] (report: "7.29 x 10^-5").
inline constexpr long double report_earth_rate_rad_s = 7.29e-5L;
/// Tilt of the geomagnetic axis from the spin axis [deg] (report: "11.7", degrees per docs/errata.md, E4).
inline constexpr long double report_tilt_deg = 11.7L;
/// The report's student number n (report: "n = 20").
inline constexpr int report_default_n = 20;
/// The report's run: number of samples (report, section 1: "54000 iterations").
inline constexpr long report_samples = 54000;
/// The report's run: time step [s] (report, section 1: "dt = 0.1 s").
inline constexpr long double report_dt_s = 0.1L;

/// East longitude of the boreal geomagnetic pole that makes the report's eq. (1) hold with
/// RAAN = GMST0 = u0 = 0 [deg] (docs/errata.md, "beta0 = +90 deg").
inline constexpr long double report_pole_lon_deg = -90.0L;

}  // namespace dipole::constants
