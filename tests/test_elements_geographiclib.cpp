// The magnetic elements and their rates against GeographicLib's MagneticModel::FieldComponents
// (an independent implementation: its own synthesis, time rule and element formulas), for
// IGRF-14 (tests/data/geographiclib/) and for WMM2025, whose GeographicLib-format files this test
// writes itself from data/WMM2025.COF (NOAA's table; no GeographicLib data file is copied or
// downloaded): the .wmm metadata and the .wmm.cof binary layout of tests/data/PROVENANCE.md.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <GeographicLib/MagneticModel.hpp>

#include "dipole/igrf.hpp"
#include "dipole/magnetic_elements.hpp"
#include "dipole/params.hpp"
#include "dipole/wmm2025.hpp"
#include "support/catch.hpp"
#include "support/geographiclib_wmm2025.hpp"
#include "support/numbers.hpp"

using namespace dipole;

namespace {

// The brief's bound for two independent double syntheses' elements: 1e-6 nT for H and F, and
// for the angles the arc they span at the field's intensity (H dD, F dI), the same per year for
// the rates. The fields agree to ~1e-10 nT (tests/test_igrf_geographiclib.cpp) and the element
// formulas add a few roundings of the 6e4 nT inputs (~1e-11 nT).
constexpr double element_nT = 1e-6;
using dipole::test::numbers::deg;
using dipole::test::numbers::nT;

/// Compares ours with GeographicLib's elements and rates at `count` random geodetic points and
/// years in the set's span, and reports the worst differences [nT, nT/yr].
void compare_elements(const GeographicLib::MagneticModel& mag, const igrf_coefficient_set& set,
                      int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const igrf_year_range years = allowed_years(set);
  double worst = 0.0, worst_rate = 0.0;
  for (int k = 0; k < count; ++k) {
    const double t = years.first_year + (years.last_year - years.first_year) * u(rng);
    const auto built = make_igrf_derivative_model<double>(t, set, {true, false});
    REQUIRE(built.ok());
    const double lat_deg = std::asin(2.0 * u(rng) - 1.0) / deg;
    const double lon_deg = -180.0 + 360.0 * u(rng);
    const double h_m = -1e3 + 1e6 * u(rng) * u(rng);  // the files' MinHeight..MaxHeight, LEO-rich
    double Be, Bn, Bu, Bet, Bnt, But;
    mag(t, lat_deg, lon_deg, h_m, Be, Bn, Bu, Bet, Bnt, But);
    double H, F, D, I, Ht, Ft, Dt, It;
    GeographicLib::MagneticModel::FieldComponents(Be, Bn, Bu, Bet, Bnt, But, H, F, D, I, Ht, Ft, Dt,
                                                  It);
    const geodetic_position<double> p{deg_to_rad<double>(lat_deg), deg_to_rad<double>(lon_deg),
                                      h_m};
    const Eigen::Vector3d B_nT = built.model().field_geodetic(p).B_NEDgd * nT;
    const Eigen::Vector3d dB_nT =
        built.secular_variation_geodetic_T_per_yr(p).dB_NEDgd_dt_T_per_yr * nT;
    const magnetic_elements<double> e = magnetic_elements_from_NED<double>(B_nT);
    const magnetic_element_rates<double> r = magnetic_element_rates_from_NED<double>(B_nT, dB_nT);
    INFO(set.display_name << " t " << t << " lat " << lat_deg << " lon " << lon_deg << " h "
                          << h_m);
    double dD = e.declination_rad - D * deg;  // D near +-180 deg: wrap
    if (dD > double(constants::pi)) dD -= 2.0 * double(constants::pi);
    if (dD < -double(constants::pi)) dD += 2.0 * double(constants::pi);
    const double d[4] = {e.horizontal - H, e.total - F, H * dD, F * (e.inclination_rad - I * deg)};
    const double dr[4] = {r.horizontal - Ht, r.total - Ft, H * (r.declination_rad - Dt * deg),
                          F * (r.inclination_rad - It * deg)};
    for (int j = 0; j < 4; ++j) {
      CHECK(std::abs(d[j]) <= element_nT);
      CHECK(std::abs(dr[j]) <= element_nT);
      worst = std::max(worst, std::abs(d[j]));
      worst_rate = std::max(worst_rate, std::abs(dr[j]));
    }
  }
  WARN(set.display_name << " elements against GeographicLib at " << count << " points: worst "
                        << worst << " nT (H, F, H dD, F dI), rates worst " << worst_rate
                        << " nT/yr");
}

}  // namespace

TEST_CASE("IGRF-14 elements and rates at 12000 points agree with GeographicLib within 1e-6 nT",
          "[igrf][elements][geographiclib]") {
  const GeographicLib::MagneticModel mag("igrf14", DIPOLE_TEST_DATA_DIR "/geographiclib");
  compare_elements(mag, igrf14, 12000, 20261216);
}

TEST_CASE("WMM2025 elements and rates at 12000 points agree with GeographicLib within 1e-6 nT",
          "[wmm][elements][geographiclib]") {
  const std::string dir = dipole::test::write_geographiclib_wmm2025();
  {
    const GeographicLib::MagneticModel mag("wmm2025", dir);
    CHECK(mag.MinTime() == 2025.0);
    CHECK(mag.MaxTime() == 2030.0);
    compare_elements(mag, wmm2025, 12000, 20261217);
  }
  std::filesystem::remove_all(dir);
}
