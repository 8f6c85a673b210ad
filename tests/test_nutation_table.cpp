// The checked-in series header holds exactly the numbers of the data file it was made from
// (data/iau2000b_nutation_77.txt, whose provenance is in data/PROVENANCE.md).
#include <fstream>
#include <sstream>
#include <string>

#include "dipole/detail/iau2000b_nutation_series.hpp"
#include "support/catch.hpp"

TEST_CASE("detail/iau2000b_nutation_series.hpp matches data/iau2000b_nutation_77.txt",
          "[earth_orientation][data]") {
  std::ifstream in(DIPOLE_NUTATION_TABLE);
  REQUIRE(in.good());
  std::string line;
  std::size_t row = 0;
  long mismatches = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    int m[5];
    double c[6];
    for (int& x : m) fields >> x;
    for (double& x : c) fields >> x;
    REQUIRE(fields);
    REQUIRE(row < 77);
    const dipole::detail::nutation_term& t = dipole::detail::iau2000b_nutation[row];
    const int hm[5] = {t.l, t.lp, t.f, t.d, t.om};
    const double hc[6] = {t.a, t.a_t, t.a_cos, t.b, t.b_t, t.b_sin};
    for (int k = 0; k < 5; ++k) mismatches += hm[k] != m[k];
    for (int k = 0; k < 6; ++k) mismatches += hc[k] != c[k];  // integers: exact
    ++row;
  }
  CHECK(row == 77);
  CHECK(mismatches == 0);
}
