// The second TU calling the IGRF API (see test_igrf_scalar.cpp): the official check values.
#include <algorithm>
#include <cmath>

#include "dipole/dipole.hpp"
#include "support/reference_csv.hpp"

double igrf_worst_official_error_nT_from_other_tu() {
  const auto rows = dipole::test::read_reference_csv("igrf14_geocentric_visible.csv");
  if (rows.size() != 400) return HUGE_VAL;
  const double deg = 3.14159265358979323846 / 180;
  double worst = 0;
  for (const auto& row : rows) {
    const Eigen::Vector3d B =
        dipole::make_igrf_model<double>(row.number("decimal_year"))
            .value
            .field(row.number("radius_km") * 1e3, row.number("colatitude_deg") * deg,
                   row.number("east_longitude_deg") * deg)
            .B_NEDgc *
        1e9;
    worst = std::max({worst, std::abs(B[0] - row.number("X_north_nT")),
                      std::abs(B[1] - row.number("Y_east_nT")),
                      std::abs(B[2] - row.number("Z_down_nT"))});
  }
  return worst;
}
