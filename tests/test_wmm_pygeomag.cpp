// WMM-format files read at run time (WMMHR2025 at degree 133, WMM2010, WMM2015, WMM2015v2,
// WMM2020) against pygeomag, an independent pure-Python implementation of NOAA's algorithm
// (tests/data/wmm_pygeomag.csv, written by tests/data/gen_wmm_pygeomag.py; provenance in
// tests/data/PROVENANCE.md): geodetic X, Y, Z at random points from -1 km to 850 km.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "dipole/io/sh_coefficient_file.hpp"
#include "dipole/params.hpp"
#include "dipole/sh_model.hpp"
#include "support/catch.hpp"

using namespace dipole;

namespace {

// pygeomag takes WGS84's b rounded to 6356.7523142 km (0.045 mm below the exact 6356.752314245
// km), which moves its geocentric point by < 0.05 mm: at the field's largest vertical gradient
// (~30 nT/km at the surface) 1.5e-6 nT. Plus both syntheses' rounding (< 5e-13 |B| = 3e-8 nT,
// test_wmmhr_geographiclib.cpp). Measured: 1.2e-6 nT worst (WMMHR2025), 0.8-1.0e-6 nT the others.
constexpr double tol_nT = 1.5e-6 + 3e-8;

}  // namespace

TEST_CASE("WMM files read at run time agree with pygeomag", "[sh_file][pygeomag]") {
  std::ifstream in(DIPOLE_TEST_DATA_DIR "/wmm_pygeomag.csv");
  REQUIRE(in);
  std::string line;
  std::getline(in, line);
  REQUIRE(line == "model,file,decimal_year,lat_deg,lon_deg,height_km,X_nT,Y_nT,Z_nT");
  std::map<std::string, sh_coefficient_table> tables;
  std::map<std::string, double> worst;
  int rows = 0;
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::string model, file, cell;
    std::getline(s, model, ',');
    std::getline(s, file, ',');
    double v[7];
    for (double& x : v) {
      std::getline(s, cell, ',');
      x = std::stod(cell);
    }
    if (tables.count(file) == 0) {
      const std::string path = file.rfind("wmm/", 0) == 0
                                   ? std::string(DIPOLE_TEST_DATA_DIR) + "/" + file
                                   : std::string(DIPOLE_DATA_DIR) + "/" + file;
      std::string why;
      INFO(why);
      REQUIRE(io::read_sh_coefficient_file(path, tables[file], why));
      CHECK(std::string(tables[file].set().name) == model);
    }
    const auto m = make_sh_model<double>(v[0], tables[file].set());
    REQUIRE(m.ok());
    const Vector3<double> B =
        m.value.field_geodetic({deg_to_rad<double>(v[1]), deg_to_rad<double>(v[2]), v[3] * 1e3})
            .B_NEDgd *
        1e9;
    const double err = (B - Vector3<double>(v[4], v[5], v[6])).cwiseAbs().maxCoeff();
    INFO(line);
    CHECK(err <= tol_nT);
    worst[model] = std::max(worst[model], err);
    ++rows;
  }
  CHECK(rows == 72);
  CHECK(tables.size() == 5);
  for (const auto& w : worst) WARN(w.first << ": worst " << w.second << " nT against pygeomag");
}
