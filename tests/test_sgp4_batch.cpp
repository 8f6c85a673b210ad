// The SGP4/SDP4 batch (dipole/sgp4_batch.hpp) against the scalar propagator, bit for bit, on
// every simd_level this processor runs: Vallado's verification set (tests/data/SGP4-VER.TLE,
// near-Earth, deep-space, both resonances, and the cases that fail) and the random element
// sets of tests/data/sgp4_random_cases.csv (four gravity/mode configurations), all pairs in
// one batch in a shuffled order so that every lane group mixes orbit classes and failures.
// The scalar path is itself checked against python-sgp4 and the verification set's listings
// (test_sgp4_verification, test_sgp4_random): equality to it is the batch's promise.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "dipole/sgp4.hpp"
#include "dipole/sgp4_batch.hpp"
#include "dipole/tle.hpp"
#include "support/catch.hpp"
#include "support/reference_csv.hpp"
#include "support/sgp4_random_cases.hpp"

namespace {

std::uint64_t bits(double x) {
  std::uint64_t u;
  std::memcpy(&u, &x, sizeof u);
  return u;
}

/// Uniform doubles in [lo, hi) from a 64-bit LCG (Knuth's MMIX constants): reproducible draws.
struct seeded_uniform {
  std::uint64_t state;
  double operator()(double lo, double hi) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * double(state >> 11) * 0x1p-53;
  }
};

struct pairs {
  std::vector<dipole::sgp4> sats;  // reserved up front: the pointers below stay valid
  std::vector<const dipole::sgp4*> sat;
  std::vector<double> seconds;
};

/// Every case of Vallado's set from its start to its stop at its step, and past the stop (where
/// the decaying cases fail).
void add_verification_set(pairs& p) {
  std::ifstream in(std::string(DIPOLE_TEST_DATA_DIR) + "/SGP4-VER.TLE");
  REQUIRE(in.good());
  std::string line1, line2;
  std::vector<std::vector<double>> times;
  while (std::getline(in, line1)) {
    if (line1.rfind("1 ", 0) != 0) continue;
    REQUIRE(std::getline(in, line2));
    double start = 0, stop = 0, step = 0;
    std::istringstream t(line2.substr(69));
    t >> start >> stop >> step;
    REQUIRE(!t.fail());
    dipole::tle elements;
    dipole::tle_parse_options lax;  // the set has lines with known-bad checksums
    lax.verify_checksum = false;
    REQUIRE(dipole::parse_tle(line1.substr(0, 69), line2.substr(0, 69), elements, lax).ok());
    p.sats.emplace_back(elements);
    std::vector<double> ts;
    for (double m = start; m <= stop + 3.0 * step; m += step) ts.push_back(m * 60.0);
    times.push_back(ts);
  }
  REQUIRE(p.sats.size() > 30);
  for (std::size_t i = 0; i < times.size(); ++i)
    for (double s : times[i]) {
      p.sat.push_back(&p.sats[i]);
      p.seconds.push_back(s);
    }
}

void add_random_sets(pairs& p) {
  for (const auto& row : dipole::test::read_reference_csv("sgp4_random_cases.csv")) {
    dipole::tle elements;
    REQUIRE(dipole::parse_tle(row.text("line1"), row.text("line2"), elements).ok());
    p.sats.emplace_back(elements, dipole::test::sgp4_options_of(row));
    p.sat.push_back(&p.sats.back());
    p.seconds.push_back(row.number("t_min") * 60.0);
  }
}

/// The first `most` near-Earth sets of p that SGP4 accepts at their epochs.
std::vector<const dipole::sgp4*> accepted_near_earth(const pairs& p, std::size_t most) {
  std::vector<const dipole::sgp4*> sets;
  for (const dipole::sgp4& s : p.sats)
    if (!s.deep_space() && s.initial_error().ok() && sets.size() < most) sets.push_back(&s);
  return sets;
}

/// Every level the batch has; the ones this processor or build lacks are skipped with a WARN.
constexpr dipole::simd_level all_levels[] = {dipole::simd_level::baseline, dipole::simd_level::avx2,
                                             dipole::simd_level::avx512};

/// Whether the batch ran at `level` (`ran`, its return); a WARN where it did not.
bool ran_at(dipole::simd_level level, bool ran) {
  if (!ran)
    WARN("level " << dipole::simd_level_name(level)
                  << " not run: this processor or build lacks it");
  return ran;
}

/// A batch's output for n pairs: the arrays sgp4_batch_output points into.
struct batch_states {
  std::vector<double> x, y, z, vx, vy, vz;
  std::vector<dipole::sgp4_error> e;
  explicit batch_states(std::size_t n) : x(n), y(n), z(n), vx(n), vy(n), vz(n), e(n) {}
  dipole::sgp4_batch_output out() {
    return {x.data(), y.data(), z.data(), vx.data(), vy.data(), vz.data(), e.data()};
  }
};

/// Sets refused at their epoch (a NaN element, e >= 1): their lanes report the refusal.
void add_refused_sets(pairs& p) {
  dipole::sgp4_elements el{20000.0, 1e-4, 0.9, 0.1, 0.001, 0.2, 0.3, 0.0011};
  el.raan_rad = std::numeric_limits<double>::quiet_NaN();
  p.sats.emplace_back(el);
  el.raan_rad = 0.1;
  el.eccentricity = 1.5;
  p.sats.emplace_back(el);
  for (std::size_t i = p.sats.size() - 2; i < p.sats.size(); ++i)
    for (double s : {0.0, 600.0}) {
      p.sat.push_back(&p.sats[i]);
      p.seconds.push_back(s);
    }
}

/// One in 16 of the resonant sets of p at times about the fast kernel's limit of 20 resonance
/// steps (14 400 to 15 120 min) and beyond it, before and after the epoch.
void add_long_resonant_times(pairs& p) {
  const std::size_t sets = p.sats.size();
  std::size_t resonant = 0;
  for (std::size_t i = 0; i < sets; ++i) {
    if (!p.sats[i].deep_resonance() || resonant++ % 16 != 0) continue;
    for (double minutes : {14500.0, 15119.0, 15120.0, 20000.0, -15119.0, -15120.0, -30000.0}) {
      p.sat.push_back(&p.sats[i]);
      p.seconds.push_back(minutes * 60.0);
    }
  }
}

/// The largest state differences of a fast batch's output b from the scalar path, by orbit
/// class, and the counts the assertions need.
struct fast_check {
  double worst_r_km[2] = {0, 0}, worst_v_km_s[2] = {0, 0};  // [near-Earth, deep-space]
  std::size_t ok[2] = {0, 0}, differ[2] = {0, 0};
  std::size_t wrong_errors = 0, failed = 0, failed_not_exact = 0;
  std::size_t long_resonant = 0, long_resonant_not_exact = 0;
};

fast_check check_states(const std::vector<const dipole::sgp4*>& sat,
                        const std::vector<double>& seconds, const batch_states& b) {
  // Beyond this |t| a resonant lane takes the scalar path (max_resonance_steps).
  const double resonance_limit_s =
      double(dipole::detail::sgp4::max_resonance_steps + 1) * 720.0 * 60.0;
  fast_check c;
  for (std::size_t k = 0; k < sat.size(); ++k) {
    const dipole::sgp4_result r = sat[k]->propagate_s(seconds[k]);
    if (b.e[k].problem != r.error.problem || bits(b.e[k].value) != bits(r.error.value))
      ++c.wrong_errors;
    const int cls = sat[k]->deep_space() ? 1 : 0;
    const double got[6] = {b.x[k], b.y[k], b.z[k], b.vx[k], b.vy[k], b.vz[k]};
    bool exact = true;
    for (int i = 0; i < 3; ++i) {
      c.worst_r_km[cls] =
          std::max(c.worst_r_km[cls], std::fabs(got[i] - r.value.position_m[i]) / 1e3);
      c.worst_v_km_s[cls] =
          std::max(c.worst_v_km_s[cls], std::fabs(got[3 + i] - r.value.velocity_m_s[i]) / 1e3);
      exact = exact && bits(got[i]) == bits(r.value.position_m[i]) &&
              bits(got[3 + i]) == bits(r.value.velocity_m_s[i]);
    }
    if (r.ok()) {
      ++c.ok[cls];
      if (!exact) ++c.differ[cls];
    } else {
      ++c.failed;
      if (!exact) ++c.failed_not_exact;
    }
    if (sat[k]->deep_resonance() && std::fabs(seconds[k]) >= resonance_limit_s) {
      ++c.long_resonant;
      if (!exact) ++c.long_resonant_not_exact;
    }
  }
  return c;
}

/// The bounds derived in docs/sgp4.md, held to the 1e-7 km and 1e-10 km/s:
/// near-Earth < 1.5e-8 km, < 3.5e-11 km/s (the lane math's ulps and the Kepler iteration
/// stopping one step apart); deep-space < 6e-8 km, < 5e-11 km/s (those, the lunar-solar
/// terms' ulps and at most 20 resonance steps' accumulated rounding of n and lambda, at up to
/// 46 000 km); failing and long resonant pairs the scalar path's, to the bit.
void check_bounds(const fast_check& c) {
  INFO("near-Earth worst " << c.worst_r_km[0] << " km, " << c.worst_v_km_s[0] << " km/s over "
                           << c.ok[0] << " states; deep-space worst " << c.worst_r_km[1] << " km, "
                           << c.worst_v_km_s[1] << " km/s over " << c.ok[1] << " states ("
                           << c.differ[1] << " not bit for bit)");
  CHECK(c.wrong_errors == 0);
  CHECK(c.failed_not_exact == 0);
  CHECK(c.long_resonant_not_exact == 0);
  CHECK(c.worst_r_km[0] <= 1e-7);
  CHECK(c.worst_v_km_s[0] <= 1e-10);
  CHECK(c.worst_r_km[1] <= 1e-7);
  CHECK(c.worst_v_km_s[1] <= 1e-10);
}

}  // namespace

TEST_CASE("The SGP4 batch equals the scalar propagator bit for bit on every simd level") {
  pairs p;
  p.sats.reserve(4000);
  add_verification_set(p);
  add_random_sets(p);
  add_refused_sets(p);
  REQUIRE(p.sats.size() < 4000);
  // A fixed shuffle (a linear congruential sequence): neighbouring lanes of different classes.
  std::uint64_t state = 12345;
  for (std::size_t i = p.sat.size() - 1; i > 0; --i) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const std::size_t j = std::size_t(state >> 33) % (i + 1);
    std::swap(p.sat[i], p.sat[j]);
    std::swap(p.seconds[i], p.seconds[j]);
  }
  // One pair fewer than a multiple of every lane count: the padded tail is exercised.
  const std::size_t n = p.sat.size() - (p.sat.size() % 8) - 1;
  std::size_t deep = 0, failed = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (p.sat[k]->deep_space()) ++deep;
    if (!p.sat[k]->propagate_s(p.seconds[k]).ok()) ++failed;
  }
  CHECK(deep > 200);   // the set's and the random deep-space cases are in the batch
  CHECK(failed > 20);  // and lanes that fail, among the others
  for (const dipole::simd_level level : all_levels) {
    INFO("level " << dipole::simd_level_name(level));
    batch_states b(n);
    if (!ran_at(level,
                dipole::sgp4_propagate_batch_at(level, n, p.sat.data(), p.seconds.data(), b.out())))
      continue;
    std::size_t mismatches = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const dipole::sgp4_result r = p.sat[k]->propagate_s(p.seconds[k]);
      const double got[6] = {b.x[k], b.y[k], b.z[k], b.vx[k], b.vy[k], b.vz[k]};
      bool same = b.e[k].problem == r.error.problem && bits(b.e[k].value) == bits(r.error.value) &&
                  std::strcmp(b.e[k].element, r.error.element) == 0;
      for (int i = 0; i < 3; ++i)
        same = same && bits(got[i]) == bits(r.value.position_m[i]) &&
               bits(got[3 + i]) == bits(r.value.velocity_m_s[i]);
      if (!same && mismatches++ < 5) {
        INFO("pair " << k << " t = " << p.seconds[k] << " s, error " << int(r.error.problem));
        CHECK(same);
      }
    }
    CHECK(mismatches == 0);
  }
  CHECK(dipole::simd_supports(dipole::simd_widest_level()));
}

namespace {

/// |got - want| in units of the last place of want (its ulp at want's magnitude).
double ulps(double got, double want) {
  const double ulp = std::nextafter(std::fabs(want), 1e300) - std::fabs(want);
  return std::fabs(got - want) / ulp;
}

}  // namespace

TEST_CASE("The lane math keeps its stated ulp bounds against glibc") {
  namespace lm = dipole::detail::lane_math;
  std::uint64_t state = 99;
  const auto uniform = [&state](double lo, double hi) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * double(state >> 11) * 0x1p-53;
  };
  double worst_sin = 0, worst_cos = 0, worst_atan2 = 0, worst_sqrt = 0;
  for (int k = 0; k < 20000; ++k) {
    // Angles as SGP4 meets them: within a few turns, and up to 1e4 rad (a mean anomaly
    // before its reduction, weeks from the epoch).
    const double x = k % 2 ? uniform(-10.0, 10.0) : uniform(-1e4, 1e4);
    double s, c;
    lm::sincos(x, s, c);
    worst_sin = std::max(worst_sin, ulps(s, std::sin(x)));
    worst_cos = std::max(worst_cos, ulps(c, std::cos(x)));
    const double y = uniform(-2.0, 2.0), z = uniform(-2.0, 2.0);
    worst_atan2 = std::max(worst_atan2, ulps(lm::atan2(y, z), std::atan2(y, z)));
    const double q = std::exp(uniform(-10.0, 10.0));
    worst_sqrt = std::max(worst_sqrt, ulps(lm::sqrt_positive(q), std::sqrt(q)));
  }
  // The bounds of lane_math.hpp (3 ulp for sin/cos after a reduction of at most 2 ulp of the
  // reduced angle; 12 ulp + 1 ulp of pi for atan2; 4 ulp for sqrt), plus 1 ulp for glibc's own
  // error in the reference.
  CHECK(worst_sin <= 4.0);
  CHECK(worst_cos <= 4.0);
  CHECK(worst_atan2 <= 14.0);
  CHECK(worst_sqrt <= 5.0);
  INFO("worst ulps: sin " << worst_sin << " cos " << worst_cos << " atan2 " << worst_atan2
                          << " sqrt " << worst_sqrt);
  CHECK(worst_sin > 0.0);  // the lane functions are not glibc's: some rounding differs
}

TEST_CASE("The fast SGP4 batch stays within 1e-7 km and 1e-10 km/s of the scalar path") {
  pairs p;
  p.sats.reserve(4000);
  add_verification_set(p);
  add_random_sets(p);
  add_refused_sets(p);
  add_long_resonant_times(p);
  // Near-Earth and deep-space pairs apart, in runs, so that whole lane blocks are of one class;
  // then the refused sets after them.
  std::vector<const dipole::sgp4*> sat;
  std::vector<double> seconds;
  for (int pass = 0; pass < 3; ++pass)
    for (std::size_t k = 0; k < p.sat.size(); ++k) {
      const int which = !p.sat[k]->initial_error().ok() ? 2 : (p.sat[k]->deep_space() ? 1 : 0);
      if (which == pass) {
        sat.push_back(p.sat[k]);
        seconds.push_back(p.seconds[k]);
      }
    }
  const std::size_t n = sat.size();
  for (const dipole::simd_level level : all_levels) {
    INFO("level " << dipole::simd_level_name(level));
    batch_states b(n);
    if (!ran_at(level, dipole::sgp4_propagate_batch_fast_at(level, n, sat.data(), seconds.data(),
                                                            b.out())))
      continue;
    const fast_check c = check_states(sat, seconds, b);
    CHECK(c.ok[0] > 800);
    CHECK(c.ok[1] > 200);
    CHECK(c.differ[0] > c.ok[0] / 2);  // the fast kernel ran (its roundings are not libm's)
    CHECK(c.differ[1] > c.ok[1] / 2);  // for the deep-space lanes too
    CHECK(c.long_resonant > 50);
    check_bounds(c);
  }
}

TEST_CASE("The fast SGP4 batch on a shuffled mix of classes and failures keeps the input order") {
  pairs p;
  p.sats.reserve(4000);
  add_verification_set(p);
  add_random_sets(p);
  add_refused_sets(p);
  add_long_resonant_times(p);
  std::uint64_t state = 777;  // a fixed shuffle: every lane block mixes classes and failures
  for (std::size_t i = p.sat.size() - 1; i > 0; --i) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const std::size_t j = std::size_t(state >> 33) % (i + 1);
    std::swap(p.sat[i], p.sat[j]);
    std::swap(p.seconds[i], p.seconds[j]);
  }
  p.sat.pop_back();  // not a multiple of the lane counts: the padded tail is exercised
  p.seconds.pop_back();
  const std::size_t n = p.sat.size();
  for (const dipole::simd_level level : all_levels) {
    INFO("level " << dipole::simd_level_name(level));
    batch_states b(n);
    if (!ran_at(level, dipole::sgp4_propagate_batch_fast_at(level, n, p.sat.data(),
                                                            p.seconds.data(), b.out())))
      continue;
    const fast_check c = check_states(p.sat, p.seconds, b);
    CHECK(c.differ[0] > c.ok[0] / 2);  // mixed blocks took the fast kernel
    CHECK(c.differ[1] > c.ok[1] / 2);
    check_bounds(c);
  }
}

TEST_CASE("The fast SGP4 batch keeps geosynchronous states within their tighter bound") {
  // The random geosynchronous sets (24-hour resonance, Lyddane's form below 0.2 rad) every 37
  // min over two days each side of the epoch: about 5000 pairs, enough that some meet the
  // Kepler iteration's stopping test within the two paths' difference (their lanes take the
  // scalar path: kepler_step_unsure).
  std::vector<dipole::sgp4> sats;
  sats.reserve(64);
  for (const auto& row : dipole::test::read_reference_csv("sgp4_random_cases.csv")) {
    if (row.text("class") != "geosynchronous" || row.number("t_min") != 0.0) continue;
    dipole::tle elements;
    REQUIRE(dipole::parse_tle(row.text("line1"), row.text("line2"), elements).ok());
    sats.emplace_back(elements, dipole::test::sgp4_options_of(row));
  }
  REQUIRE(sats.size() > 20);
  REQUIRE(sats.size() <= 64);
  std::vector<const dipole::sgp4*> sat;
  std::vector<double> seconds;
  for (double minutes = -2880.0; minutes <= 2880.0; minutes += 37.0)
    for (const dipole::sgp4& s : sats) {
      REQUIRE(s.deep_resonance());
      sat.push_back(&s);
      seconds.push_back(minutes * 60.0);
    }
  const std::size_t n = sat.size();
  for (const dipole::simd_level level : all_levels) {
    INFO("level " << dipole::simd_level_name(level));
    batch_states b(n);
    if (!ran_at(level, dipole::sgp4_propagate_batch_fast_at(level, n, sat.data(), seconds.data(),
                                                            b.out())))
      continue;
    const fast_check c = check_states(sat, seconds, b);
    INFO("geosynchronous worst " << c.worst_r_km[1] << " km, " << c.worst_v_km_s[1] << " km/s");
    CHECK(c.wrong_errors == 0);
    CHECK(c.differ[1] > c.ok[1] / 2);
    // docs/sgp4.md at r < 4.3e4 km: 1e-13 relative from the lane math (4.3e-9 km) and at most
    // 4 resonance steps' rounding of lambda and n (< 1e-13 rad, 4.3e-9 km); v < 3.1 km/s.
    CHECK(c.worst_r_km[1] <= 1e-8);
    CHECK(c.worst_v_km_s[1] <= 1e-12);
  }
}

TEST_CASE("The deep-space lanes reduce as fmod and flag the Kepler stopping test's band") {
  namespace ds = dipole::detail::sgp4;
  constexpr double turn = 6.283185307179586;
  std::uint64_t state = 4242;
  const auto uniform = [&state](double lo, double hi) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * double(state >> 11) * 0x1p-53;
  };
  double worst = 0;
  std::size_t wrong_range = 0;
  for (int k = 0; k < 20000; ++k) {
    // Angles as the deep-space lanes meet them: a few turns, and a mean anomaly of years.
    const double x = k % 3 == 0 ? uniform(-20.0, 20.0) : uniform(-2e5, 2e5);
    const double got = ds::fmod_turn(x), want = std::fmod(x, turn);
    // fmod's range: the sign of x, magnitude below the turn.
    if (!(std::fabs(got) < turn) || (got != 0.0 && (got < 0.0) != (x < 0.0))) ++wrong_range;
    worst = std::max(worst, ulps(got, want) * (std::fabs(want) < 1e-3 ? 0.0 : 1.0));
  }
  for (double x : {0.0, turn, -turn, 3.0 * turn, std::nextafter(turn, 0.0), 1e-300})
    CHECK(std::fabs(ds::fmod_turn(x) - std::fmod(x, turn)) <= 1e-15);  // at the multiples
  CHECK(wrong_range == 0);
  CHECK(worst <= 1.0);  // fmod_turn's bound (x - k T1 exact, one rounding of k T2)
  // The Kepler guard: a step within 10 % of the 1e-12 rad test, in a deep-space lane.
  CHECK(ds::kepler_step_unsure(-1.05e-12));
  CHECK(ds::kepler_step_unsure(0.95e-12));
  CHECK(!ds::kepler_step_unsure(1.2e-12));
  CHECK(!ds::kepler_step_unsure(0.8e-12));
  ds::deep_space_lanes<4> lanes;
  for (std::size_t l = 0; l < 4; ++l) lanes.clear_lane(l);
  lanes.deep[0] = lanes.deep[1] = 1.0;  // lanes 2 and 3 near-Earth
  const double unsure[4] = {1.0, 0.0, 0.0, 1.0};
  lanes.redo_if_deep(unsure);
  CHECK(lanes.redo[0] == 1.0);
  CHECK(lanes.redo[1] == 0.0);
  CHECK(lanes.redo[2] == 0.0);
  CHECK(lanes.redo[3] == 0.0);
}

TEST_CASE(
    "The fast SGP4 grid (sets x times) stays within 1e-7 km and 1e-10 km/s of the scalar path") {
  // Every distinct set of Vallado's verification set, the random sets and the refused sets, in
  // a fixed shuffle (blocks of lanes mix near-Earth, deep-space, failing and refused sets), at
  // 7 times each: the set's own times spread over its test span and past it (decaying cases
  // fail there), so that a block's lanes fail at different times.
  pairs p;
  p.sats.reserve(4000);
  add_verification_set(p);
  add_random_sets(p);
  add_refused_sets(p);
  std::vector<const dipole::sgp4*> sets;
  std::vector<double> last_s;  // the latest time of each set in p
  for (std::size_t k = 0; k < p.sat.size(); ++k) {
    if (sets.empty() || sets.back() != p.sat[k]) {
      sets.push_back(p.sat[k]);
      last_s.push_back(0.0);
    }
    last_s.back() = std::max(last_s.back(), std::fabs(p.seconds[k]));
  }
  std::uint64_t state = 777;
  for (std::size_t i = sets.size() - 1; i > 0; --i) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const std::size_t j = std::size_t(state >> 33) % (i + 1);
    std::swap(sets[i], sets[j]);
    std::swap(last_s[i], last_s[j]);
  }
  const std::size_t n = sets.size() - (sets.size() % 8) - 3;  // a tail of 5 in the last block
  constexpr std::size_t times = 7;
  std::vector<double> seconds(n * times);
  for (std::size_t j = 0; j < times; ++j)
    for (std::size_t i = 0; i < n; ++i)  // -1/6 of the span .. 4/3 of it
      seconds[j * n + i] = (double(j) - 1.0) / 4.5 * (last_s[i] > 0.0 ? last_s[i] : 86400.0);
  std::vector<double> storage(dipole::sgp4_batch_sets::storage_size(n));
  const dipole::sgp4_batch_sets grid(sets.data(), n, storage.data());
  REQUIRE(grid.size() == n);
  const std::size_t count = n * times;
  for (const dipole::simd_level level :
       {dipole::simd_level::baseline, dipole::simd_level::avx2, dipole::simd_level::avx512}) {
    INFO("level " << dipole::simd_level_name(level));
    std::vector<double> x(count), y(count), z(count), vx(count), vy(count), vz(count);
    std::vector<dipole::sgp4_error> e(count);
    const dipole::sgp4_batch_output out{x.data(),  y.data(),  z.data(), vx.data(),
                                        vy.data(), vz.data(), e.data()};
    if (!dipole::sgp4_propagate_grid_fast_at(level, grid, times, seconds.data(), out)) {
      WARN("level " << dipole::simd_level_name(level)
                    << " not run: this processor or build lacks it");
      continue;
    }
    double worst_r_km[2] = {0, 0}, worst_v_km_s[2] = {0, 0};  // [near-Earth, deep-space]
    std::size_t wrong_errors = 0, not_exact = 0, failed = 0, ok[2] = {0, 0}, differ[2] = {0, 0};
    for (std::size_t j = 0; j < times; ++j)
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t k = j * n + i;
        const dipole::sgp4_result r = sets[i]->propagate_s(seconds[k]);
        if (e[k].problem != r.error.problem || bits(e[k].value) != bits(r.error.value))
          ++wrong_errors;
        const double got[6] = {x[k], y[k], z[k], vx[k], vy[k], vz[k]};
        bool same = true;
        double r_km = 0, v_km_s = 0;
        for (int c = 0; c < 3; ++c) {
          r_km = std::max(r_km, std::fabs(got[c] - r.value.position_m[c]) / 1e3);
          v_km_s = std::max(v_km_s, std::fabs(got[3 + c] - r.value.velocity_m_s[c]) / 1e3);
          same = same && bits(got[c]) == bits(r.value.position_m[c]) &&
                 bits(got[3 + c]) == bits(r.value.velocity_m_s[c]);
        }
        if (!r.ok()) ++failed;
        // Failing pairs are the scalar path's (its fallback), to the bit.
        if (!r.ok() && !same) ++not_exact;
        if (r.ok()) {
          const int cls = sets[i]->deep_space() ? 1 : 0;
          ++ok[cls];
          if (!same) ++differ[cls];
          worst_r_km[cls] = std::max(worst_r_km[cls], r_km);
          worst_v_km_s[cls] = std::max(worst_v_km_s[cls], v_km_s);
        }
      }
    CHECK(failed > 20);  // failing lanes among the others
    CHECK(ok[0] > 4000);
    CHECK(ok[1] > 500);
    CHECK(differ[0] > ok[0] / 2);  // the fast kernel ran (its roundings are not libm's)
    CHECK(differ[1] > ok[1] / 2);  // for the deep-space lanes too
    CHECK(wrong_errors == 0);
    CHECK(not_exact == 0);
    // The bounds derived in docs/sgp4.md (see check_bounds), held to 1e-7 km and 1e-10 km/s.
    INFO("grid " << dipole::simd_level_name(level) << ": near-Earth worst " << worst_r_km[0]
                 << " km, " << worst_v_km_s[0] << " km/s over " << ok[0]
                 << " states; deep-space worst " << worst_r_km[1] << " km, " << worst_v_km_s[1]
                 << " km/s over " << ok[1]);
    CHECK(worst_r_km[0] <= 1e-7);
    CHECK(worst_v_km_s[0] <= 1e-10);
    CHECK(worst_r_km[1] <= 1e-7);
    CHECK(worst_v_km_s[1] <= 1e-10);
  }
}

TEST_CASE("The lane math's small-angle sine and rotation keep their stated bounds") {
  namespace lm = dipole::detail::lane_math;
  std::uint64_t state = 4242;
  const auto uniform = [&state](double lo, double hi) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * double(state >> 11) * 0x1p-53;
  };
  double worst_small = 0, worst_rotate = 0;
  for (int k = 0; k < 20000; ++k) {
    const double d = uniform(-lm::small_angle, lm::small_angle);
    double s, c;
    lm::sincos_small(d, s, c);
    worst_small = std::max({worst_small, ulps(s, std::sin(d)), ulps(c, std::cos(d))});
    const double x = uniform(-4.0, 4.0);
    lm::rotate(std::sin(x), std::cos(x), d, s, c);
    worst_rotate =
        std::max({worst_rotate, std::fabs(s - std::sin(x + d)), std::fabs(c - std::cos(x + d))});
  }
  INFO("worst: sincos_small " << worst_small << " ulp, rotate " << worst_rotate);
  // sincos_small: 1.2 ulp (Horner's 1 ulp; the truncation, d^10/11! < 2.4e-17 relative to
  // sin d at |d| <= 1/8, 0.11 ulp) plus glibc's own 1 ulp (and 1 ulp for the rounding of d's
  // sine inside the products).
  CHECK(worst_small <= 3.0);
  // rotate: the inputs' 1 ulp each (glibc) times |cos d|, |sin d| <= 1, the rotation's 2 ulp of
  // 1 (2.2e-16 each), the reference's rounding of x + d (1 ulp of 4, 8.9e-16, times |cos| <= 1)
  // and glibc's 1 ulp: under 1.6e-15.
  CHECK(worst_rotate <= 1.6e-15);
}

TEST_CASE(
    "The fast SGP4 batch and grid send pairs more than 30 days from epoch to the scalar path") {
  // The fast kernel's bound is derived for |t| <= 30 days (docs/sgp4.md): beyond, each state
  // and error must be propagate_s's to the bit; at 29.5 days the fast kernel still runs.
  pairs p;
  p.sats.reserve(4000);
  add_random_sets(p);
  std::vector<const dipole::sgp4*> sets;
  for (const dipole::sgp4* s : p.sat)
    if (!s->deep_space() && s->initial_error().ok() && sets.size() < 93) sets.push_back(s);
  REQUIRE(sets.size() == 93);  // 11 blocks of 8 and a tail of 5
  const double day = 86400.0;
  const double at_s[] = {29.5 * day, 30.5 * day, -30.5 * day, 120.0 * day};
  constexpr std::size_t times = 4;
  const std::size_t n = sets.size(), count = n * times;
  std::vector<const dipole::sgp4*> pair_sat(count);
  std::vector<double> seconds(count);
  for (std::size_t j = 0; j < times; ++j)
    for (std::size_t i = 0; i < n; ++i) {
      pair_sat[j * n + i] = sets[i];
      seconds[j * n + i] = at_s[j];
    }
  std::vector<double> storage(dipole::sgp4_batch_sets::storage_size(n));
  const dipole::sgp4_batch_sets grid(sets.data(), n, storage.data());
  for (const dipole::simd_level level : all_levels)
    for (const bool use_grid : {false, true}) {
      INFO("level " << dipole::simd_level_name(level) << (use_grid ? ", grid" : ", pairs"));
      batch_states b(count);
      const bool ran = use_grid ? dipole::sgp4_propagate_grid_fast_at(level, grid, times,
                                                                      seconds.data(), b.out())
                                : dipole::sgp4_propagate_batch_fast_at(
                                      level, count, pair_sat.data(), seconds.data(), b.out());
      if (!ran_at(level, ran)) continue;
      std::size_t beyond_not_exact = 0, within_ok = 0, within_differ = 0;
      double worst_within_km = 0;
      for (std::size_t k = 0; k < count; ++k) {
        const dipole::sgp4_result r = pair_sat[k]->propagate_s(seconds[k]);
        const double got[6] = {b.x[k], b.y[k], b.z[k], b.vx[k], b.vy[k], b.vz[k]};
        bool same = b.e[k].problem == r.error.problem && bits(b.e[k].value) == bits(r.error.value);
        for (int c = 0; c < 3; ++c) {
          same = same && bits(got[c]) == bits(r.value.position_m[c]) &&
                 bits(got[3 + c]) == bits(r.value.velocity_m_s[c]);
          if (k < n && r.ok())
            worst_within_km =
                std::max(worst_within_km, std::fabs(got[c] - r.value.position_m[c]) / 1e3);
        }
        if (k >= n && !same) ++beyond_not_exact;
        if (k < n && r.ok()) {
          ++within_ok;
          if (!same) ++within_differ;
        }
      }
      CHECK(beyond_not_exact == 0);
      CHECK(within_ok > 40);
      CHECK(within_differ > within_ok / 2);  // at 29.5 days the fast kernel's own roundings
      CHECK(worst_within_km <= 1e-7);        // docs/sgp4.md's bound, held to the 1e-7 km
    }
}

TEST_CASE(
    "The fast SGP4 grid rotates its sines between times within the bound, on even, uneven "
    "and long grids") {
  // Near-Earth sets (Vallado's, with the ones that decay or leave the eccentricity range within
  // hours, then random ones): 7 blocks of 8 and a tail of 5. The grid takes each time's sines
  // of M_DF, omega and the node by rotating the previous time's (angle_carry) and starts
  // Kepler's iteration from the last root (kepler_start), full sines every angle_carry::reseed
  // times, where M_DF moved more than rotate_limit and before E's rotation budget runs out.
  pairs p;
  p.sats.reserve(4000);
  add_verification_set(p);
  add_random_sets(p);
  const std::vector<const dipole::sgp4*> sets = accepted_near_earth(p, 61);
  REQUIRE(sets.size() == 61);
  const std::size_t n = sets.size();
  // Seconds since each set's epoch: even (60 s from -30 min, 160 times: past two orbits, so U
  // and the node wrap), uneven (steps of 1 to 100 s: some move M_DF beyond rotate_limit, 0.11
  // rad, where the block takes full sines), long (20 s, 600 times: 18 reseeds).
  std::vector<std::vector<double>> grids(3);
  for (int j = 0; j < 160; ++j) grids[0].push_back(-1800.0 + 60.0 * j);
  std::uint64_t state = 31337;
  double t = -600.0;
  for (int j = 0; j < 160; ++j) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    t += 1.0 + 99.0 * double(state >> 11) * 0x1p-53;
    grids[1].push_back(t);
  }
  for (int j = 0; j < 600; ++j) grids[2].push_back(3600.0 + 20.0 * j);
  std::vector<double> storage(dipole::sgp4_batch_sets::storage_size(n));
  const dipole::sgp4_batch_sets grid(sets.data(), n, storage.data());
  for (std::size_t g = 0; g < grids.size(); ++g) {
    const std::size_t times = grids[g].size(), count = n * times;
    std::vector<const dipole::sgp4*> pair_sat(count);
    std::vector<double> seconds(count);
    for (std::size_t j = 0; j < times; ++j)
      for (std::size_t i = 0; i < n; ++i) {
        pair_sat[j * n + i] = sets[i];
        seconds[j * n + i] = grids[g][j];
      }
    std::vector<dipole::sgp4_result> want(count);
    std::size_t failing = 0;
    for (std::size_t k = 0; k < count; ++k) {
      want[k] = pair_sat[k]->propagate_s(seconds[k]);
      if (!want[k].ok()) ++failing;
    }
    CHECK(failing > 20);  // lanes fail among the others
    for (const dipole::simd_level level : all_levels) {
      INFO("grid " << g << ", level " << dipole::simd_level_name(level));
      batch_states b(count), pair_fast(count);
      if (!ran_at(level,
                  dipole::sgp4_propagate_grid_fast_at(level, grid, times, seconds.data(), b.out())))
        continue;
      REQUIRE(dipole::sgp4_propagate_batch_fast_at(level, count, pair_sat.data(), seconds.data(),
                                                   pair_fast.out()));
      double worst_r_km = 0, worst_v_km_s = 0;
      std::size_t wrong = 0, ok = 0, differ = 0, not_pairs = 0;
      for (std::size_t k = 0; k < count; ++k) {
        const dipole::sgp4_result& r = want[k];
        const double got[6] = {b.x[k], b.y[k], b.z[k], b.vx[k], b.vy[k], b.vz[k]};
        const double pair[6] = {pair_fast.x[k],  pair_fast.y[k],  pair_fast.z[k],
                                pair_fast.vx[k], pair_fast.vy[k], pair_fast.vz[k]};
        bool same = true, same_as_pairs = true;
        for (int c = 0; c < 3; ++c) {
          worst_r_km = std::max(worst_r_km, std::fabs(got[c] - r.value.position_m[c]) / 1e3);
          worst_v_km_s =
              std::max(worst_v_km_s, std::fabs(got[3 + c] - r.value.velocity_m_s[c]) / 1e3);
          same = same && bits(got[c]) == bits(r.value.position_m[c]) &&
                 bits(got[3 + c]) == bits(r.value.velocity_m_s[c]);
          same_as_pairs = same_as_pairs && bits(got[c]) == bits(pair[c]) &&
                          bits(got[3 + c]) == bits(pair[3 + c]);
        }
        if (b.e[k].problem != r.error.problem || bits(b.e[k].value) != bits(r.error.value) ||
            (!r.ok() && !same))
          ++wrong;  // errors and failing states: the scalar path's, to the bit
        if (r.ok()) {
          ++ok;
          if (!same) ++differ;
          if (!same_as_pairs) ++not_pairs;
        }
      }
      INFO("worst " << worst_r_km << " km, " << worst_v_km_s << " km/s over " << ok << " states; "
                    << not_pairs << " differ from the pair API's");
      CHECK(wrong == 0);
      CHECK(differ > ok / 2);  // the fast kernel ran
      // The rotated sines are not the full ones the pair API takes (to the last bits): the grid
      // rotated for most of the even and long grids' times.
      if (g != 1) CHECK(not_pairs > ok / 2);
      // docs/sgp4.md's bound with the rotations' drift (< 6.5e-8 km, < 9.4e-11 km/s), held to
      // the 1e-7 km and 1e-10 km/s as the other tests.
      CHECK(worst_r_km <= 1e-7);
      CHECK(worst_v_km_s <= 1e-10);
    }
  }
}

TEST_CASE("The grid's carried sines drift by at most their stated bound a rotation") {
  // detail::sgp4_fast::carried_sincos over 4000 successive angles of each lane without a full
  // sine in between (the grid reseeds every angle_carry::reseed = 32 times), against glibc.
  namespace f = dipole::detail::sgp4_fast;
  namespace lm = dipole::detail::lane_math;
  constexpr std::size_t N = 4;
  seeded_uniform uniform{2718};
  f::angle_carry<N> carry{};
  double x[N], s[N], c[N], moved_far[N] = {0, 0, 0, 0};
  // Angles as M_DF meets them (up to 3000 rad, lanes of both signs) and as Kepler's U (within
  // a turn, wrapping: kepler_start reduces the step; dE/dU = 1 and no curvature, so its start
  // is U itself).
  for (const bool wraps : {false, true}) {
    INFO((wraps ? "reduced angles" : "unreduced angles"));
    for (std::size_t l = 0; l < N; ++l)
      x[l] = wraps ? uniform(-3.0, 3.0) : uniform(-3000.0, 3000.0);
    const auto sines = [&](bool rotate) {
      if (!wraps) return f::carried_sincos(&carry, f::carried_M, rotate, x, s, c, moved_far);
      double start[N];
      if (rotate) {
        f::kepler_start(carry, x, start, s, c, moved_far);
      } else {
        for (std::size_t l = 0; l < N; ++l) lm::sincos(x[l], s[l], c[l]), start[l] = x[l];
      }
      for (std::size_t l = 0; l < N; ++l) {
        REQUIRE(start[l] == x[l]);  // U + (E' - U') + (dU - dU), with E' = U': exactly U
        carry.x[f::carried_E][l] = x[l], carry.U[l] = x[l];
        carry.s[f::carried_E][l] = s[l], carry.c[f::carried_E][l] = c[l];
        carry.slope[l] = 1.0, carry.curve[l] = 0.0;
      }
    };
    sines(false);
    double worst_ratio = 0;
    for (int k = 1; k <= 4000; ++k) {
      for (std::size_t l = 0; l < N; ++l) {
        x[l] += uniform(-0.9, 0.9) * lm::small_angle;
        if (wraps) x[l] = lm::reduce_turn(x[l]);
      }
      sines(true);
      for (std::size_t l = 0; l < N; ++l) {
        const double err =
            std::max(std::fabs(s[l] - std::sin(x[l])), std::fabs(c[l] - std::cos(x[l])));
        // The seed's 4 ulp (lane_math::sincos, 8.9e-16) and per rotation the step's rounding
        // (< 5.6e-17), sincos_small's 1.2 ulp of sin d and cos d times |c|, |s| <= 1
        // (1.4e-16) and the rotation's two products and sum, 1.5 ulp of 1 (3.3e-16): under
        // 5.3e-16 a step; plus glibc's 1 ulp in the reference. kepler_start's reduced steps
        // also round U - U1, near 2 pi at a wrap (4.4e-16): docs/sgp4.md's unit, 9.7e-16.
        const double per_step = wraps ? 9.7e-16 : 5.3e-16;
        worst_ratio = std::max(worst_ratio, err / (8.9e-16 + 1.1e-16 + per_step * k));
      }
    }
    INFO("worst error over its bound " << worst_ratio);
    CHECK(worst_ratio <= 1.0);
    CHECK(worst_ratio > 0.0);
    for (double m : moved_far) CHECK(m == 0.0);  // no step beyond small_angle
  }
}

TEST_CASE("The grid's Kepler start from the last time's root is within its Taylor bound") {
  // detail::sgp4_fast::kepler_start against roots of E - axn sin E + ayn cos E = U solved in
  // long double: the last root E1 at U1, then the start for U = U1 + dU.
  namespace f = dipole::detail::sgp4_fast;
  namespace lm = dipole::detail::lane_math;
  constexpr std::size_t N = 4;
  seeded_uniform uniform{1618};
  const auto root = [](double axn_d, double ayn_d, double U_d) {
    const auto axn = static_cast<long double>(axn_d), ayn = static_cast<long double>(ayn_d);
    const auto U = static_cast<long double>(U_d);
    long double E = U;
    for (int k = 0; k < 60; ++k)
      E -= (E - axn * std::sin(E) + ayn * std::cos(E) - U) /
           (1.0L - axn * std::cos(E) - ayn * std::sin(E));
    return static_cast<double>(E);
  };
  double worst_ratio = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    f::angle_carry<N> carry{};
    double U[N], E0[N], s[N], c[N], moved_far[N] = {0, 0, 0, 0}, want[N], bound[N];
    for (std::size_t l = 0; l < N; ++l) {
      const double e = uniform(0.0, 0.1), w = uniform(-3.1, 3.1);
      const double axn = e * std::cos(w), ayn = e * std::sin(w);
      const double U1 = uniform(-3.1, 3.1), dU = uniform(-0.1, 0.1);
      const double E1 = root(axn, ayn, U1);
      const double g = 1.0 / (1.0 - axn * std::cos(E1) - ayn * std::sin(E1));
      carry.x[f::carried_E][l] = E1, carry.U[l] = U1;
      carry.s[f::carried_E][l] = std::sin(E1), carry.c[f::carried_E][l] = std::cos(E1);
      carry.slope[l] = g;
      carry.curve[l] = -0.5 * (axn * std::sin(E1) - ayn * std::cos(E1)) * g * g * g;
      U[l] = lm::reduce_turn(U1 + dU);
      // The root at U, in U's turn. The start misses it by the series' remainder: at most
      // |d3E/dU3| |dU|^3 / 6 with |d3E/dU3| = |-f3 g^4 + 3 f2^2 g^5| <= e g^4 + 3 e^2 g^5
      // (f2, f3: the derivatives of f, at most e; g = dE/dU <= 1 / (1 - e)); plus E1's and the
      // sums' roundings, a few ulp of 4: 1e-15 rad.
      want[l] = root(axn, ayn, U[l]);
      const double gmax = 1.0 / (1.0 - e);
      bound[l] = (e * std::pow(gmax, 4) + 3.0 * e * e * std::pow(gmax, 5)) *
                     std::pow(std::fabs(dU), 3) / 6.0 +
                 1e-15;
    }
    f::kepler_start(carry, U, E0, s, c, moved_far);
    for (std::size_t l = 0; l < N; ++l) {
      worst_ratio = std::max(worst_ratio, std::fabs(E0[l] - want[l]) / bound[l]);
      // The rotated sine is E0's: glibc's 1 ulp in the carried sine (1.1e-16), the rotation's
      // 5.3e-16 (the test above), E0's roundings against the rotation's angle (|E0| < 3.3:
      // 4 ulp of 2, 1.8e-15).
      CHECK(std::fabs(s[l] - std::sin(E0[l])) <= 1.1e-16 + 5.3e-16 + 1.8e-15);
      CHECK(std::fabs(c[l] - std::cos(E0[l])) <= 1.1e-16 + 5.3e-16 + 1.8e-15);
      CHECK(moved_far[l] == 0.0);
    }
  }
  INFO("worst miss over its bound " << worst_ratio);
  CHECK(worst_ratio <= 1.0);
  CHECK(worst_ratio > 0.01);  // the bound is not loose beyond use

  // A step the series would take beyond small_angle (dE/dU = 2, as e = 0.5 at perigee) falls
  // back to E1 + dU; a dU beyond small_angle marks the lane as moved far.
  f::angle_carry<N> carry{};
  double U[N] = {0.1, -0.1, 0.2, 0.0}, E0[N], s[N], c[N], moved_far[N] = {0, 0, 0, 0};
  for (std::size_t l = 0; l < N; ++l) {
    carry.x[f::carried_E][l] = 0.0, carry.U[l] = 0.0, carry.s[f::carried_E][l] = 0.0;
    carry.c[f::carried_E][l] = 1.0, carry.slope[l] = 2.0, carry.curve[l] = 0.0;
  }
  f::kepler_start(carry, U, E0, s, c, moved_far);
  CHECK(E0[0] == 0.1);
  CHECK(E0[1] == -0.1);
  // The fallback's sines are those of E1 + dU: rotating (0, 1) rounds nothing, so they are
  // sincos_small's (1.2 ulp) against glibc's (1 ulp): 2.2 ulp of sin 0.1 (ulp 2^-56) and of
  // cos 0.1 (ulp 2^-53).
  CHECK(std::fabs(s[0] - std::sin(0.1)) <= 2.2 * 0x1p-56);
  CHECK(std::fabs(c[1] - std::cos(-0.1)) <= 2.2 * 0x1p-53);
  CHECK(moved_far[0] == 0.0);
  CHECK(moved_far[2] == 1.0);
  CHECK(E0[3] == 0.0);
  CHECK(moved_far[3] == 0.0);
}

TEST_CASE("The grid counts E + omega's carried roundings and reseeds before their budget") {
  // Eight near-Earth sets with e0 in [1e-4, 0.005] a minute apart: from the second time on,
  // the start from the last root (kepler_start) meets Kepler's stop at the first Newton step,
  // so each rotated time adds the start's 2 units and one step's (a start at U, or a wrong
  // slope or curvature of the series, needs two steps: 4).
  namespace f = dipole::detail::sgp4_fast;
  constexpr std::size_t N = 8;
  pairs p;
  p.sats.reserve(4000);
  add_verification_set(p);
  add_random_sets(p);
  const std::vector<const dipole::sgp4*> near = accepted_near_earth(p, p.sats.size());
  std::vector<double> storage(dipole::sgp4_batch_sets::storage_size(near.size()));
  const dipole::sgp4_batch_sets all(near.data(), near.size(), storage.data());
  std::vector<const dipole::sgp4*> chosen;
  for (std::size_t i = 0; i < near.size() && chosen.size() < N; ++i) {
    const double e0 = all.constants(i)[f::e0 * all.stride()];
    const double n0 = all.constants(i)[f::n0 * all.stride()];               // rad/min
    if (e0 >= 1e-4 && e0 <= 0.005 && n0 > 0.05) chosen.push_back(near[i]);  // LEO: < 126 min
  }
  REQUIRE(chosen.size() == N);
  std::vector<double> block_storage(dipole::sgp4_batch_sets::storage_size(N));
  const dipole::sgp4_batch_sets block(chosen.data(), N, block_storage.data());
  f::angle_carry<N> carry{};
  double r[3][N], v[3][N], failed[N];
  for (int j = 0; j < 20; ++j) {
    double t[N];
    for (double& tl : t) tl = 10.0 + j;  // minutes since each epoch
    carry.rotate = j > 0;
    const int before = carry.kepler_rotations;
    REQUIRE(dipole::sgp4_batch_access::fast_block<int(N)>(block.constants(0), block.stride(), t, r,
                                                          v, failed, nullptr, &carry));
    INFO("time " << j);
    if (j == 0) {
      CHECK(carry.kepler_rotations >= 2);  // from U: at least two steps for e0 >= 1e-4
    } else {
      REQUIRE(carry.rotate);  // a minute moves M_DF < rotate_limit
      CHECK(carry.kepler_rotations == before + 3);
    }
  }
  // The driver's rule: no rotation at a reseed or where a time could pass the budget.
  f::angle_carry<N> rule{};
  CHECK_FALSE(rule.may_rotate(0));
  CHECK(rule.may_rotate(1));
  CHECK(rule.may_rotate(rule.reseed - 1));
  CHECK_FALSE(rule.may_rotate(rule.reseed));
  rule.kepler_rotations = rule.kepler_budget - rule.kepler_most_a_time;
  CHECK(rule.may_rotate(5));
  rule.kepler_rotations += 1;
  CHECK_FALSE(rule.may_rotate(5));
}

TEST_CASE("The fast SGP4 grid's deep-space lanes share the resonance steps across their times") {
  // The random geosynchronous, Molniya and high deep-space sets (both resonances and none, in
  // mixed blocks), at times out of order, both sides of the epoch, at the 720-min step
  // boundaries and past the kernel's 20 steps: the grid keeps each block's integrator states
  // from time to time (deep_space_lanes::fill_steps), the pair API starts each block afresh,
  // so equal bits show the shared steps are those each time would take alone.
  std::vector<dipole::sgp4> sats;
  sats.reserve(128);
  for (const auto& row : dipole::test::read_reference_csv("sgp4_random_cases.csv")) {
    const std::string cls = row.text("class");
    if (row.number("t_min") != 0.0 ||
        (cls != "geosynchronous" && cls != "molniya" && cls != "high"))
      continue;
    dipole::tle elements;
    REQUIRE(dipole::parse_tle(row.text("line1"), row.text("line2"), elements).ok());
    dipole::sgp4 s(elements, dipole::test::sgp4_options_of(row));
    if (s.deep_space() && s.initial_error().ok() && sats.size() < 128) sats.push_back(s);
  }
  std::vector<const dipole::sgp4*> sets;
  for (const dipole::sgp4& s : sats) sets.push_back(&s);
  sets.resize(sets.size() - sets.size() % 8);  // whole blocks: the two APIs' blocks alike
  const std::size_t n = sets.size();
  std::size_t resonant = 0;
  for (const dipole::sgp4* s : sets)
    if (s->deep_resonance()) ++resonant;
  REQUIRE(n >= 64);
  CHECK(resonant >= 48);
  CHECK(resonant + 8 <= n);  // non-resonant lanes among them
  const double minutes[] = {1500.0,  -800.0, 719.0, 720.0,  7300.0, -14390.0, 14500.0,
                            15120.0, 1440.0, 0.0,   -720.0, 3000.5, -15120.0, 10.0};
  const std::size_t times = std::size(minutes);
  std::vector<double> seconds(n * times);
  std::vector<const dipole::sgp4*> sat(n * times);
  for (std::size_t j = 0; j < times; ++j)
    for (std::size_t i = 0; i < n; ++i) {
      seconds[j * n + i] = minutes[j] * 60.0;
      sat[j * n + i] = sets[i];
    }
  std::vector<double> storage(dipole::sgp4_batch_sets::storage_size(n));
  const dipole::sgp4_batch_sets grid(sets.data(), n, storage.data());
  for (const dipole::simd_level level : all_levels) {
    INFO("level " << dipole::simd_level_name(level));
    batch_states g(n * times), b(n * times);
    if (!ran_at(level,
                dipole::sgp4_propagate_grid_fast_at(level, grid, times, seconds.data(), g.out())))
      continue;
    for (std::size_t j = 0; j < times; ++j) {
      const dipole::sgp4_batch_output at{
          b.x.data() + j * n,  b.y.data() + j * n,  b.z.data() + j * n, b.vx.data() + j * n,
          b.vy.data() + j * n, b.vz.data() + j * n, b.e.data() + j * n};
      REQUIRE(
          dipole::sgp4_propagate_batch_fast_at(level, n, sets.data(), seconds.data() + j * n, at));
    }
    std::size_t differ = 0;
    for (std::size_t k = 0; k < n * times; ++k)
      if (bits(g.x[k]) != bits(b.x[k]) || bits(g.y[k]) != bits(b.y[k]) ||
          bits(g.z[k]) != bits(b.z[k]) || bits(g.vx[k]) != bits(b.vx[k]) ||
          bits(g.vy[k]) != bits(b.vy[k]) || bits(g.vz[k]) != bits(b.vz[k]) ||
          g.e[k].problem != b.e[k].problem)
        ++differ;
    CHECK(differ == 0);
    const fast_check c = check_states(sat, seconds, g);
    CHECK(c.differ[1] > c.ok[1] / 2);        // the fast kernel ran
    CHECK(c.long_resonant >= 2 * resonant);  // +-15 120 min: the scalar path's bits
    check_bounds(c);
  }
}
