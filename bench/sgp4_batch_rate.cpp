// States per second of the SGP4 batch (dipole/sgp4_batch.hpp) on one core, at each simd level
// this processor runs, against the scalar sgp4::propagate_s loop, for the near-Earth and the
// deep-space sets of a GP catalogue apart: every set at every time of a grid, the lanes across
// the sets at each time; and the fast grid (sgp4_propagate_grid_fast: sgp4_batch_sets built
// once, outside the timing, each block of sets at every time). Checks first that every level's
// exact states equal the scalar loop's bit for bit. A benchmark, not a test; bench/sgp4_batch_vs_wheel.py runs it next to the `sgp4`
// wheel's SatrecArray.sgp4 on the same sets and times.
//
// usage: sgp4_batch_rate CATALOGUE START_UNIX_S STEP_S TIMES [ROUNDS]
// Prints one line per (class, method): "rate CLASS METHOD STATES NS_PER_STATE" (medians of
// ROUNDS passes, 7 by default, in the thread's CPU time), "worst CLASS fast_LEVEL DR km DV
// km/s" and "worst CLASS grid_LEVEL ..." (the fast batch and grid against the scalar loop) and
// "sets CLASS N".

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "dipole/io/gp_reader.hpp"
#include "dipole/sgp4.hpp"
#include "dipole/sgp4_batch.hpp"

namespace {

struct grid_class {
  const char* name;
  std::vector<const dipole::sgp4*> sat;
  std::vector<const dipole::gp_elements*> gp;
  std::vector<double> seconds;  // [time][set]
};

struct states {
  std::vector<double> x, y, z, vx, vy, vz;
  std::vector<dipole::sgp4_error> e;
  explicit states(std::size_t n) : x(n), y(n), z(n), vx(n), vy(n), vz(n), e(n) {}
  dipole::sgp4_batch_output at(std::size_t k) {
    return {x.data() + k,  y.data() + k,  z.data() + k, vx.data() + k,
            vy.data() + k, vz.data() + k, e.data() + k};
  }
};

void scalar_pass(const grid_class& c, std::size_t times, states& s) {
  const std::size_t n = c.sat.size();
  for (std::size_t j = 0; j < times; ++j)
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t k = j * n + i;
      const dipole::sgp4_result r = c.sat[i]->propagate_s(c.seconds[k]);
      s.x[k] = r.value.position_m[0], s.y[k] = r.value.position_m[1];
      s.z[k] = r.value.position_m[2];
      s.vx[k] = r.value.velocity_m_s[0], s.vy[k] = r.value.velocity_m_s[1];
      s.vz[k] = r.value.velocity_m_s[2];
      s.e[k] = r.error;
    }
}

void batch_pass(dipole::simd_level level, const grid_class& c, std::size_t times, states& s) {
  const std::size_t n = c.sat.size();
  for (std::size_t j = 0; j < times; ++j)
    dipole::sgp4_propagate_batch_at(level, n, c.sat.data(), c.seconds.data() + j * n, s.at(j * n));
}

void fast_pass(dipole::simd_level level, const grid_class& c, std::size_t times, states& s) {
  const std::size_t n = c.sat.size();
  for (std::size_t j = 0; j < times; ++j)
    dipole::sgp4_propagate_batch_fast_at(level, n, c.sat.data(), c.seconds.data() + j * n,
                                         s.at(j * n));
}

void grid_pass(dipole::simd_level level, const dipole::sgp4_batch_sets& sets, const grid_class& c,
               std::size_t times, states& s) {
  dipole::sgp4_propagate_grid_fast_at(level, sets, times, c.seconds.data(), s.at(0));
}

/// The largest difference of position [km] and velocity [km/s] components.
void worst(const states& a, const states& b, double& dr_km, double& dv_km_s) {
  dr_km = dv_km_s = 0.0;
  for (std::size_t k = 0; k < a.x.size(); ++k) {
    dr_km = std::max({dr_km, std::fabs(a.x[k] - b.x[k]) / 1e3, std::fabs(a.y[k] - b.y[k]) / 1e3,
                      std::fabs(a.z[k] - b.z[k]) / 1e3});
    dv_km_s = std::max({dv_km_s, std::fabs(a.vx[k] - b.vx[k]) / 1e3,
                        std::fabs(a.vy[k] - b.vy[k]) / 1e3, std::fabs(a.vz[k] - b.vz[k]) / 1e3});
  }
}

bool same_bits(const states& a, const states& b) {
  const auto eq = [](const std::vector<double>& u, const std::vector<double>& v) {
    return std::memcmp(u.data(), v.data(), u.size() * sizeof(double)) == 0;
  };
  bool codes = true;
  for (std::size_t k = 0; k < a.e.size(); ++k) codes = codes && a.e[k].problem == b.e[k].problem;
  return codes && eq(a.x, b.x) && eq(a.y, b.y) && eq(a.z, b.z) && eq(a.vx, b.vx) &&
         eq(a.vy, b.vy) && eq(a.vz, b.vz);
}

template <class F>
double median_ns_per_state(int rounds, std::size_t count, F pass) {
  std::vector<double> ns;
  // The thread's CPU time: the machine may be shared (its wall time would count the others).
  const auto cpu_ns = [] {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) * 1e9 + double(ts.tv_nsec);
  };
  for (int r = 0; r < rounds; ++r) {
    const double t0 = cpu_ns();
    pass();
    ns.push_back((cpu_ns() - t0) / double(count));
  }
  std::sort(ns.begin(), ns.end());
  return ns[ns.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: sgp4_batch_rate CATALOGUE START_UNIX_S STEP_S TIMES [ROUNDS]\n");
    return 2;
  }
  std::vector<dipole::io::gp_record> records;
  std::string why;
  if (!dipole::io::read_gp_file(argv[1], records, why)) {
    std::fprintf(stderr, "sgp4_batch_rate: %s\n", why.c_str());
    return 2;
  }
  const std::int64_t start_ns = std::atoll(argv[2]) * 1'000'000'000LL;
  const double step_s = std::atof(argv[3]);
  const auto times = std::size_t(std::atol(argv[4]));
  const int rounds = argc > 5 ? std::atoi(argv[5]) : 7;
  std::vector<dipole::sgp4> sats;
  sats.reserve(records.size());
  for (const auto& rec : records) sats.emplace_back(dipole::sgp4_elements_of(rec.elements).value);
  grid_class classes[2] = {{"near_earth", {}, {}, {}}, {"deep_space", {}, {}, {}}};
  for (std::size_t i = 0; i < sats.size(); ++i) {
    grid_class& c = classes[sats[i].deep_space() ? 1 : 0];
    c.sat.push_back(&sats[i]);
    c.gp.push_back(&records[i].elements);
  }
  for (grid_class& c : classes) {
    const std::size_t n = c.sat.size();
    std::printf("sets %s %zu\n", c.name, n);
    if (n == 0) continue;
    c.seconds.resize(n * times);
    for (std::size_t j = 0; j < times; ++j)
      for (std::size_t i = 0; i < n; ++i)
        c.seconds[j * n + i] = dipole::seconds_since_epoch_of_unix_ns(
            *c.gp[i], start_ns + std::int64_t(double(j) * step_s * 1e9));
    const std::size_t count = n * times;
    states reference(count), got(count);
    scalar_pass(c, times, reference);
    std::printf("rate %s scalar %zu %.2f\n", c.name, count,
                median_ns_per_state(rounds, count, [&] { scalar_pass(c, times, got); }));
    for (const dipole::simd_level level :
         {dipole::simd_level::baseline, dipole::simd_level::avx2, dipole::simd_level::avx512}) {
      if (!dipole::simd_supports(level)) continue;
      batch_pass(level, c, times, got);
      if (!same_bits(reference, got)) {
        std::fprintf(stderr, "sgp4_batch_rate: level %s differs from the scalar path\n",
                     dipole::simd_level_name(level));
        return 1;
      }
      std::printf("rate %s batch_%s %zu %.2f\n", c.name, dipole::simd_level_name(level), count,
                  median_ns_per_state(rounds, count, [&] { batch_pass(level, c, times, got); }));
      fast_pass(level, c, times, got);
      double dr = 0, dv = 0;
      worst(reference, got, dr, dv);
      std::printf("rate %s fast_%s %zu %.2f\n", c.name, dipole::simd_level_name(level), count,
                  median_ns_per_state(rounds, count, [&] { fast_pass(level, c, times, got); }));
      std::printf("worst %s fast_%s %.3g km %.3g km/s\n", c.name, dipole::simd_level_name(level),
                  dr, dv);
      std::vector<double> storage(dipole::sgp4_batch_sets::storage_size(c.sat.size()));
      const dipole::sgp4_batch_sets sets(c.sat.data(), c.sat.size(), storage.data());
      grid_pass(level, sets, c, times, got);
      worst(reference, got, dr, dv);
      std::printf(
          "rate %s grid_%s %zu %.2f\n", c.name, dipole::simd_level_name(level), count,
          median_ns_per_state(rounds, count, [&] { grid_pass(level, sets, c, times, got); }));
      std::printf("worst %s grid_%s %.3g km %.3g km/s\n", c.name, dipole::simd_level_name(level),
                  dr, dv);
    }
  }
  return 0;
}
