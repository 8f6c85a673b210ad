// The SGP4/SDP4 batch (dipole/sgp4_batch.hpp) against the scalar propagator, bit for bit, on
// every simd_level this processor runs: Vallado's verification set (tests/data/SGP4-VER.TLE,
// near-Earth, deep-space, both resonances, and the cases that fail) and the random element
// sets of tests/data/sgp4_random_cases.csv (four gravity/mode configurations), all pairs in
// one batch in a shuffled order so that every lane group mixes orbit classes and failures.
// The scalar path is itself checked against python-sgp4 and the verification set's listings
// (test_sgp4_verification, test_sgp4_random): equality to it is the batch's promise.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "dipole/sgp4.hpp"
#include "dipole/sgp4_batch.hpp"
#include "dipole/tle.hpp"
#include "support/catch.hpp"
#include "support/reference_csv.hpp"

namespace {

std::uint64_t bits(double x) {
  std::uint64_t u;
  std::memcpy(&u, &x, sizeof u);
  return u;
}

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

dipole::sgp4_options options_of(const dipole::test::csv_row& row) {
  dipole::sgp4_options o;
  const std::string& g = row.text("gravity");
  o.gravity = g == "wgs84"      ? dipole::sgp4_gravity::wgs84
              : g == "wgs72old" ? dipole::sgp4_gravity::wgs72_old
                                : dipole::sgp4_gravity::wgs72;
  o.mode = row.text("mode") == "a" ? dipole::sgp4_mode::afspc : dipole::sgp4_mode::improved;
  return o;
}

void add_random_sets(pairs& p) {
  for (const auto& row : dipole::test::read_reference_csv("sgp4_random_cases.csv")) {
    dipole::tle elements;
    REQUIRE(dipole::parse_tle(row.text("line1"), row.text("line2"), elements).ok());
    p.sats.emplace_back(elements, options_of(row));
    p.sat.push_back(&p.sats.back());
    p.seconds.push_back(row.number("t_min") * 60.0);
  }
}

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
  CHECK(deep > 200);    // the set's and the random deep-space cases are in the batch
  CHECK(failed > 20);   // and lanes that fail, among the others
  for (const dipole::simd_level level :
       {dipole::simd_level::baseline, dipole::simd_level::avx2, dipole::simd_level::avx512}) {
    INFO("level " << dipole::simd_level_name(level));
    std::vector<double> x(n), y(n), z(n), vx(n), vy(n), vz(n);
    std::vector<dipole::sgp4_error> e(n);
    const dipole::sgp4_batch_output out{x.data(),  y.data(),  z.data(), vx.data(),
                                        vy.data(), vz.data(), e.data()};
    if (!dipole::sgp4_propagate_batch_at(level, n, p.sat.data(), p.seconds.data(), out)) {
      WARN("level " << dipole::simd_level_name(level)
                    << " not run: this processor or build lacks it");
      continue;
    }
    std::size_t mismatches = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const dipole::sgp4_result r = p.sat[k]->propagate_s(p.seconds[k]);
      const double got[6] = {x[k], y[k], z[k], vx[k], vy[k], vz[k]};
      bool same = e[k].problem == r.error.problem && bits(e[k].value) == bits(r.error.value) &&
                  std::strcmp(e[k].element, r.error.element) == 0;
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
