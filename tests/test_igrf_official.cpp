// Published official values: every row of the IGRF-14 check files (igrf14syn output,
// tests/data/igrf14_*_visible.csv, provenance in tests/data/PROVENANCE.md).
#include <algorithm>
#include <cmath>
#include <string>

#include "dipole/igrf.hpp"
#include "dipole/params.hpp"
#include "support/catch.hpp"
#include "support/igrf_tolerance.hpp"
#include "support/reference_csv.hpp"

using namespace dipole;
using dipole::test::csv_row;
using dipole::test::read_reference_csv;

namespace {

struct official_point {
  long double year, radius_or_alt_km, colat_deg, lon_deg;
  Eigen::Vector3d XYZ_nT;
  double F_nT;
};

official_point parse(const csv_row& row, const char* second_column) {
  return {
      std::stold(row.text("decimal_year")),
      std::stold(row.text(second_column)),
      std::stold(row.text("colatitude_deg")),
      std::stold(row.text("east_longitude_deg")),
      Eigen::Vector3d(row.number("X_north_nT"), row.number("Y_east_nT"), row.number("Z_down_nT")),
      row.number("F_nT")};
}

template <class S>
geocentric_ned_field<S> geocentric_field(const official_point& p) {
  const auto built = make_igrf_model<S>(static_cast<S>(p.year));
  REQUIRE(built.ok());
  return built.value.field(static_cast<S>(p.radius_or_alt_km * 1000.0L), deg_to_rad<S>(p.colat_deg),
                           deg_to_rad<S>(p.lon_deg));
}

template <class S>
geodetic_ned_field<S> geodetic_field(const official_point& p) {
  const auto built = make_igrf_model<S>(static_cast<S>(p.year));
  REQUIRE(built.ok());
  const geodetic_position<S> g{deg_to_rad<S>(90.0L - p.colat_deg), deg_to_rad<S>(p.lon_deg),
                               static_cast<S>(p.radius_or_alt_km * 1000.0L)};
  return built.value.field_geodetic(g);
}

Eigen::Vector3d in_nT(const Eigen::Vector3d& B_T) { return B_T * 1e9; }

}  // namespace

TEST_CASE("all 400 geocentric check values within 0.1 nT per component", "[igrf][official]") {
  const auto rows = read_reference_csv("igrf14_geocentric_visible.csv");
  REQUIRE(rows.size() == 400);
  double worst = 0.0;
  int after_2030 = 0;
  for (const auto& row : rows) {
    const official_point p = parse(row, "radius_km");
    INFO("year " << row.text("decimal_year") << " r " << row.text("radius_km") << " colat "
                 << row.text("colatitude_deg") << " lon " << row.text("east_longitude_deg"));
    const Eigen::Vector3d XYZ = in_nT(geocentric_field<double>(p).B_NEDgc);
    const double err = (XYZ - p.XYZ_nT).cwiseAbs().maxCoeff();
    worst = std::max(worst, err);
    CHECK(err <= test::igrf_official_nT);
    CHECK(std::abs(XYZ.norm() - p.F_nT) <= test::igrf_official_nT);
    if (p.year > 2030.0L) ++after_2030;
  }
  INFO("worst component error " << worst << " nT");
  // The file is not our own output: its values are printed as the official program prints
  // them, to 5 decimals (ours are shortest round-trip), and they differ from ours at the level
  // of an independent synthesis (0.014 nT measured, PROVENANCE.md), far above the 5e-6 nT
  // its printing alone would leave if it were our output rounded.
  for (const auto& row : rows)
    for (const char* c : {"X_north_nT", "Y_east_nT", "Z_down_nT", "F_nT"}) {
      const std::string& v = row.text(c);
      INFO(c << " = " << v);
      CHECK(v.size() > 6);
      CHECK(v.find('.') == v.size() - 6);
    }
  CHECK(worst > 1e-3);
  CHECK(after_2030 > 0);  // the SV extrapolation to 2035 is covered
}

TEST_CASE("all 400 geodetic check values within 0.1 nT per component", "[igrf][official]") {
  const auto rows = read_reference_csv("igrf14_geodetic_visible.csv");
  REQUIRE(rows.size() == 400);
  int polar = 0;
  for (const auto& row : rows) {
    const official_point p = parse(row, "altitude_km");
    INFO("year " << row.text("decimal_year") << " h " << row.text("altitude_km") << " colat "
                 << row.text("colatitude_deg") << " lon " << row.text("east_longitude_deg"));
    const Eigen::Vector3d XYZ = in_nT(geodetic_field<double>(p).B_NEDgd);
    CHECK((XYZ - p.XYZ_nT).cwiseAbs().maxCoeff() <= test::igrf_official_nT);
    CHECK(std::abs(XYZ.norm() - p.F_nT) <= test::igrf_official_nT);
    if (p.colat_deg < 10.0L || p.colat_deg > 170.0L) ++polar;
  }
  CHECK(polar > 0);  // where the geodetic and geocentric frames differ most in position
}

TEST_CASE("the geodetic file is not the geocentric one: the frame rotation matters",
          "[igrf][official]") {
  // Regression guard: evaluating the geodetic rows as if geocentric (altitude + a, no psi
  // rotation) must miss the official values by far more than 0.1 nT somewhere.
  const auto rows = read_reference_csv("igrf14_geodetic_visible.csv");
  double worst = 0.0;
  for (const auto& row : rows) {
    official_point p = parse(row, "altitude_km");
    p.radius_or_alt_km += 6371.2L;
    worst = std::max(worst,
                     (in_nT(geocentric_field<double>(p).B_NEDgc) - p.XYZ_nT).cwiseAbs().maxCoeff());
  }
  CHECK(worst > 100.0);
}

TEMPLATE_TEST_CASE("float and double agree at the official points within the synthesis bound",
                   "[igrf][official][float]", float, double) {
  // The scalar type's own rounding, isolated: the same (rounded-to-S) inputs evaluated in S and
  // in long double.
  using S = TestType;
  for (const char* file : {"igrf14_geocentric_visible.csv", "igrf14_geodetic_visible.csv"}) {
    const bool geodetic = std::string(file).find("geodetic") != std::string::npos;
    for (const auto& row : read_reference_csv(file)) {
      const official_point p = parse(row, geodetic ? "altitude_km" : "radius_km");
      const S year = static_cast<S>(p.year);
      const S second = static_cast<S>(p.radius_or_alt_km * 1000.0L);
      const S colat = deg_to_rad<S>(p.colat_deg), lon = deg_to_rad<S>(p.lon_deg);
      const auto ms = make_igrf_model<S>(double(year)).value;
      const auto ml = make_igrf_model<long double>(double(year)).value;
      Vector3<S> Bs;
      Vector3<long double> Bl;
      if (geodetic) {
        const S lat = deg_to_rad<S>(90.0L - p.colat_deg);
        Bs = ms.field_geodetic({lat, lon, second}).B_NEDgd;
        Bl = ml.field_geodetic({(long double)lat, (long double)lon, (long double)second}).B_NEDgd;
      } else {
        Bs = ms.field(second, colat, lon).B_NEDgc;
        Bl = ml.field((long double)second, (long double)colat, (long double)lon).B_NEDgc;
      }
      const long double bound = static_cast<long double>(test::igrf_synthesis_rel<S>) * Bl.norm();
      CHECK((Bs.template cast<long double>() - Bl).norm() <= bound);
    }
  }
}
