// How far apart the inertial frames are: GCRF vs EME2000 (the frame bias) and GCRF vs TEME (the
// precession since J2000 plus nutation) at a few dates, against bounds from the precession rate
// and the nutation amplitudes. The printed numbers are the ones docs/time-and-frames.md quotes.
#include <cmath>
#include <cstdio>

#include "dipole/earth_orientation.hpp"
#include "support/catch.hpp"
#include "support/rotation_angle.hpp"

namespace {

using dipole::test::rotation_angle;

}  // namespace

TEST_CASE("GCRF, EME2000 and TEME: the angles between them at 1980, 2000, 2025, 2050",
          "[earth_orientation]") {
  const double one_arcsec_rad = dipole::rad_per_arcsec;
  const dipole::Matrix3<double> eme = dipole::gcrf_to_eme2000();
  for (const int year : {1980, 2000, 2025, 2050}) {
    const auto utc = dipole::utc_to_julian_date(dipole::utc_civil{year, 1, 1, 12, 0, 0.0});
    REQUIRE(utc.ok());
    const auto tt = dipole::utc_to_tt(utc.value);
    const auto ut1 = dipole::utc_to_ut1(utc.value);
    REQUIRE(tt.ok());
    REQUIRE(ut1.ok());
    const dipole::Matrix3<double> teme = dipole::gcrf_to_teme(tt.value, ut1.value);
    const double to_teme = rotation_angle(teme, dipole::Matrix3<double>::Identity());
    const double eme_to_teme = rotation_angle(teme, eme);
    const double t = dipole::julian_centuries_since_j2000(tt.value);
    std::printf("%d-01-01 12:00 UTC: GCRF->TEME %.3f arcsec, EME2000->TEME %.3f arcsec\n", year,
                to_teme / one_arcsec_rad, eme_to_teme / one_arcsec_rad);
    // The precession part turns the frame by the general precession in longitude, 5028.8
    // arcsec/century (IERS Conventions (2010) eq. 5.39's psi_A rate times its geometry gives
    // this to < 0.1 %); nutation adds at most 17.2 + 1.3 arcsec in longitude and 9.2 + 0.6 in
    // obliquity (the largest terms), under 22 arcsec together.
    CHECK(std::fabs(to_teme / one_arcsec_rad - 5028.8 * std::fabs(t)) <= 22.0);
  }
  // The frame bias: 23.15 mas, the same at every date (IERS Conventions (2010) section 5.4.4).
  const double bias = rotation_angle(eme, dipole::Matrix3<double>::Identity());
  std::printf("GCRF->EME2000 (frame bias): %.4f mas\n", bias / one_arcsec_rad * 1e3);
  // The IAU 2000 bias xi0 = -16.617, eta0 = -6.8192, dalpha0 = -14.6 mas is a rotation of
  // sqrt(sum of squares) = 23.1471 mas; the IAU 2006 angles at t = 0 realise the same bias to
  // the microarcsecond (their printed decimals), hence 0.005 mas.
  CHECK(std::fabs(bias / one_arcsec_rad * 1e3 - 23.1471) <= 0.005);
}
