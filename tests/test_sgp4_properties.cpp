// SGP4 beyond the reference files: errors in the epoch elements, independence of earlier calls,
// no allocation, and what float would cost (the reason basic_sgp4 is double only).
#include "support/counting_new.hpp"  // first: it sets up Eigen's malloc guard

#include <cmath>
#include <limits>
#include <string>

#include "dipole/sgp4.hpp"
#include "dipole/tle.hpp"
#include "support/catch.hpp"

namespace {

const char* const iss1 = "1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927";
const char* const iss2 = "2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537";
// MOLNIYA 1-36 (verification set): 12-h resonance, the integrated case.
const char* const molniya1 =
    "1 09880U 77021A   06176.56157475  .00000421  00000-0  10000-3 0  9814";
const char* const molniya2 =
    "2 09880  64.5968 349.3786 7069051 270.0229  16.3320  2.00813614112380";
// MINOTAUR R/B (verification set): perigee 51 km below the surface at epoch.
const char* const minotaur1 =
    "1 28872U 05037B   05333.02012661  .25992681  00000-0  24476-3 0  1534";
const char* const minotaur2 =
    "2 28872  96.4736 157.9986 0303955 244.0492 110.6523 16.46015938 10708";

dipole::tle parsed(const char* l1, const char* l2) {
  dipole::tle t;
  REQUIRE(dipole::parse_tle(l1, l2, t).ok());
  return t;
}

double round_to_float(double x) { return static_cast<double>(static_cast<float>(x)); }

}  // namespace

TEST_CASE("Epoch elements outside the theory give codes 1 and 2 at every time") {
  dipole::sgp4_elements el = dipole::sgp4_elements::from(parsed(iss1, iss2));
  struct {
    const char* what;
    double ecc, n_rad_s;
    dipole::sgp4_error_code code;
  } cases[] = {{"e = 1", 1.0, el.mean_motion_rad_s, dipole::sgp4_error_code::mean_elements},
               {"e < 0", -0.01, el.mean_motion_rad_s, dipole::sgp4_error_code::mean_elements},
               {"n = 0", 0.001, 0.0, dipole::sgp4_error_code::mean_motion},
               {"n < 0", 0.001, -1e-3, dipole::sgp4_error_code::mean_motion}};
  for (const auto& c : cases) {
    INFO(c.what);
    el.eccentricity = c.ecc;
    el.mean_motion_rad_s = c.n_rad_s;
    const dipole::sgp4 sat(el);
    CHECK(sat.initial_error().problem == c.code);
    // The value is SI: the eccentricity, or the mean motion in rad/s as given.
    CHECK(sat.initial_error().value ==
          (c.code == dipole::sgp4_error_code::mean_motion ? c.n_rad_s : c.ecc));
    for (double t : {0.0, 100.0, -100.0}) {
      const dipole::sgp4_result r = sat.propagate_minutes(t);
      CHECK(r.error.problem == c.code);
      CHECK(r.value.position_m.isZero());
    }
  }
}

TEST_CASE("Code 5 (sub-orbital epoch elements) is not raised: decay shows as code 6") {
  const dipole::sgp4 sat(parsed(minotaur1, minotaur2));
  CHECK(sat.initial_error().ok());
  CHECK(sat.propagate_minutes(0.0).ok());  // tcppver.out lists this state
  const dipole::sgp4_result later = sat.propagate_minutes(60.0);
  CHECK(later.error.problem == dipole::sgp4_error_code::decayed);
  // The radius in metres (SI): below one WGS-72 Earth radius, and not a value in Earth radii.
  CHECK(later.error.value < 6378135.0);
  CHECK(later.error.value > 1000.0);
  CHECK(std::string(dipole::to_string(later.error.problem)).find("decayed") != std::string::npos);
}

TEST_CASE("propagate_minutes() depends on the time alone, not on earlier calls") {
  const dipole::tle t = parsed(molniya1, molniya2);
  const dipole::sgp4 fresh(t);
  const dipole::sgp4 used(t);
  REQUIRE(used.deep_space());
  // Visit times out of order and across the epoch, as a cached integrator would resume them.
  for (double visit : {2880.0, -1440.0, 300.0, 10000.0}) CHECK(used.propagate_minutes(visit).ok());
  for (double tm : {5000.0, -700.0, 719.0, 721.0, 1440.0}) {
    INFO("t = " << tm);
    const dipole::sgp4_result a = fresh.propagate_minutes(tm);
    const dipole::sgp4_result b = used.propagate_minutes(tm);
    CHECK(a.value.position_m == b.value.position_m);  // bit for bit
    CHECK(a.value.velocity_m_s == b.value.velocity_m_s);
  }
}

TEST_CASE("Parsing and propagating allocate nothing") {
  REQUIRE(dipole::test::allocation_counter_works());
  const long before = dipole::test::allocation_count.load();
  Eigen::internal::set_is_malloc_allowed(false);
  double sum = 0;
  const char* const sets[2][2] = {{iss1, iss2}, {molniya1, molniya2}};
  for (const auto& lines : sets) {
    dipole::tle t;
    const bool ok = dipole::parse_tle(lines[0], lines[1], t).ok();
    const dipole::sgp4 sat(t);
    for (int k = -10; k <= 10; ++k) sum += sat.propagate_minutes(144.0 * k).value.position_m[0];
    sum += ok ? 1.0 : 0.0;
    // The GP element set's path: parse, check, start SGP4, the UTC day count.
    dipole::gp_elements g;
    const bool gp_ok = dipole::parse_tle(lines[0], lines[1], g).ok();
    const auto start = dipole::sgp4_elements_of(g);
    const dipole::sgp4 from_gp(start.value);
    const dipole::tai_instant later{dipole::instant_of(g.epoch).s + 3600, 0};
    sum += from_gp.propagate_s(dipole::seconds_since_epoch(g, later)).value.position_m[0];
    sum += gp_ok && start.ok() && dipole::check(dipole::gp_metadata{}).ok() ? 1.0 : 0.0;
  }
  Eigen::internal::set_is_malloc_allowed(true);
  CHECK(dipole::test::allocation_count.load() == before);
  CHECK(std::isfinite(sum));
}

TEST_CASE("float's cost, measured: rounding the elements and the time to float") {
  // basic_sgp4<float> is refused at compile time (tests/compile_fail/sgp4_float.cpp). Even with
  // exact arithmetic, float inputs alone move the satellite by metres within a day; the measured
  // values here are those docs/sgp4.md quotes. The bounds are loose around them, and both sides
  // could fail: the lower one if float were harmless, the upper one if it were catastrophic.
  const dipole::sgp4_elements el = dipole::sgp4_elements::from(parsed(iss1, iss2));
  dipole::sgp4_elements f = el;
  f.epoch_days_since_1950 = round_to_float(el.epoch_days_since_1950);
  f.bstar_per_earth_radius = round_to_float(el.bstar_per_earth_radius);
  f.inclination_rad = round_to_float(el.inclination_rad);
  f.raan_rad = round_to_float(el.raan_rad);
  f.eccentricity = round_to_float(el.eccentricity);
  f.arg_perigee_rad = round_to_float(el.arg_perigee_rad);
  f.mean_anomaly_rad = round_to_float(el.mean_anomaly_rad);
  f.mean_motion_rad_s = round_to_float(el.mean_motion_rad_s);
  const dipole::sgp4 exact(el), rounded(f);
  const double day = 1440.0;
  const double elements_cost_m = (rounded.propagate_minutes(day).value.position_m -
                                  exact.propagate_minutes(day).value.position_m)
                                     .norm();
  CHECK(elements_cost_m > 10.0);  // measured 18.6 m
  CHECK(elements_cost_m < 100.0);
  // The time since epoch as float seconds (ulp 7.8 ms near one day): the along-track error.
  const double t_s = day * 60.0 + 0.123456789;
  const double t_float_min = round_to_float(t_s) / 60.0;
  const double time_cost_m = (exact.propagate_minutes(t_float_min).value.position_m -
                              exact.propagate_minutes(t_s / 60.0).value.position_m)
                                 .norm();
  CHECK(time_cost_m > 5.0);  // measured 11.9 m
  CHECK(time_cost_m < 60.0);
}

TEST_CASE("Non-finite elements and inclinations outside [0, pi] are refused by name (codes 7, 8)") {
  const dipole::sgp4_elements good = dipole::sgp4_elements::from(parsed(iss1, iss2));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct {
    const char* element;
    double dipole::sgp4_elements::*field;
    double value;
    dipole::sgp4_error_code code;
  } cases[] = {
      {"epoch_days_since_1950", &dipole::sgp4_elements::epoch_days_since_1950, nan,
       dipole::sgp4_error_code::not_finite},
      {"bstar_per_earth_radius", &dipole::sgp4_elements::bstar_per_earth_radius, inf,
       dipole::sgp4_error_code::not_finite},
      {"inclination_rad", &dipole::sgp4_elements::inclination_rad, nan,
       dipole::sgp4_error_code::not_finite},
      {"raan_rad", &dipole::sgp4_elements::raan_rad, -inf, dipole::sgp4_error_code::not_finite},
      {"eccentricity", &dipole::sgp4_elements::eccentricity, nan,
       dipole::sgp4_error_code::not_finite},
      {"arg_perigee_rad", &dipole::sgp4_elements::arg_perigee_rad, nan,
       dipole::sgp4_error_code::not_finite},
      {"mean_anomaly_rad", &dipole::sgp4_elements::mean_anomaly_rad, inf,
       dipole::sgp4_error_code::not_finite},
      {"mean_motion_rad_s", &dipole::sgp4_elements::mean_motion_rad_s, nan,
       dipole::sgp4_error_code::not_finite},
      {"inclination_rad", &dipole::sgp4_elements::inclination_rad, -1e-3,
       dipole::sgp4_error_code::out_of_range},
      {"inclination_rad", &dipole::sgp4_elements::inclination_rad, 3.2,
       dipole::sgp4_error_code::out_of_range},
  };
  for (const auto& c : cases) {
    INFO(c.element << " = " << c.value);
    dipole::sgp4_elements el = good;
    el.*c.field = c.value;
    const dipole::sgp4 sat(el);
    CHECK(sat.initial_error().problem == c.code);
    CHECK(std::string(sat.initial_error().element) == c.element);
    if (std::isnan(c.value)) {
      CHECK(std::isnan(sat.initial_error().value));
    } else {
      CHECK(sat.initial_error().value == c.value);
    }
    const dipole::sgp4_result r = sat.propagate_s(600.0);
    CHECK(r.error.problem == c.code);
    CHECK(r.value.position_m.isZero());
  }
  // The limits themselves are allowed: i = 0 and i = pi (equatorial, direct and retrograde).
  for (double i : {0.0, static_cast<double>(dipole::constants::pi)}) {
    dipole::sgp4_elements el = good;
    el.inclination_rad = i;
    const dipole::sgp4_result r = dipole::sgp4(el).propagate_s(600.0);
    CHECK(r.ok());
    CHECK(r.value.position_m.allFinite());
  }
}

TEST_CASE("propagate_s takes seconds: the same state as propagate_minutes at t / 60") {
  const dipole::tle t = parsed(iss1, iss2);
  const dipole::sgp4 sat(t);
  for (double seconds : {-86400.0, 0.0, 5400.0, 86400.0}) {
    // Same arithmetic after the one division by 60: identical bits.
    CHECK(sat.propagate_s(seconds).value.position_m ==
          sat.propagate_minutes(seconds / 60.0).value.position_m);
  }
  // From a UTC instant: 90 min after the epoch (epoch_utc + 90/1440 day).
  const dipole::julian_date epoch = t.epoch_utc();
  const dipole::julian_date later{epoch.jd1, epoch.jd2 + 90.0 / 1440.0};
  const double s = dipole::seconds_since_epoch(t, later);
  CHECK(std::fabs(s - 5400.0) < 1e-9);  // rounding of jd2 (ulp 1.1e-16 day = 1e-11 s), x 86400
  // 10 us of time moves the ISS by < 0.1 m; the position difference bounds the time error.
  CHECK(
      (sat.propagate_s(s).value.position_m - sat.propagate_minutes(90.0).value.position_m).norm() <
      1e-3);
}
