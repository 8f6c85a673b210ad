#pragma once
// Random civil UTC instants over 1972-2050 for the ERFA cross-checks, one in five in the last
// minute of a day that ends with a leap second (second 0 to 60.999...). Fixed seed.
#include <cstddef>
#include <random>

#include "dipole/time.hpp"

namespace dipole::test {

class random_utc {
 public:
  explicit random_utc(unsigned long long seed) : rng_(seed) {}

  utc_civil next() {
    const leap_second_table table = default_leap_seconds();
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    if (unit(rng_) < 0.2) {
      // The day before a new TAI-UTC value (the first entry starts UTC and has none before it).
      std::uniform_int_distribution<std::size_t> pick(1, table.size - 1);
      const leap_second_entry& e = table.entries[pick(rng_)];
      const calendar_date d = date_from_mjd(mjd_from_date(e.year, e.month, 1) - 1);
      return {d.year, d.month, d.day, 23, 59, 61.0 * unit(rng_)};
    }
    std::uniform_int_distribution<long> day(mjd_from_date(1972, 1, 1), mjd_from_date(2050, 12, 31));
    const calendar_date d = date_from_mjd(day(rng_));
    std::uniform_int_distribution<int> hour(0, 23), minute(0, 59);
    return {d.year, d.month, d.day, hour(rng_), minute(rng_), 60.0 * unit(rng_)};
  }

 private:
  std::mt19937_64 rng_;
};

}  // namespace dipole::test
