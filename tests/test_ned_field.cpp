// The field at points in their NED frame, each at its own year (include/dipole/ned_field.hpp),
// against the library's one-point paths that it promises to equal bit for bit: the series'
// field_E rotated by dcm_NED_E (geocentric) or taken at the WGS84 position (geodetic), and the
// epoch dipole's closed form. The one-point paths are tested against official values and
// GeographicLib elsewhere (test_igrf_official, test_igrf_geographiclib, test_igrf_series).
#include <cmath>
#include <cstddef>
#include <memory>
#include <random>
#include <vector>

#include "dipole/ned_field.hpp"
#include "support/catch.hpp"

namespace {

using dipole::Matrix3;
using dipole::Vector3;

struct points {
  std::vector<double> year, r_or_h_m, colat, lon;
};

/// Random points: years over IGRF-14's span (several per segment), radii from the surface to
/// 4 Earth radii (heights -1 km to 2000 km for geodetic), every colatitude and longitude.
points random_points(std::size_t n, bool geodetic, unsigned seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> year(1900.0, 2030.0), r(6.371e6, 2.5e7), h(-1e3, 2e6),
      colat(0.0, 3.141592653589793), lon(-3.141592653589793, 3.141592653589793);
  points p;
  for (std::size_t k = 0; k < n; ++k) {
    p.year.push_back(year(g));
    p.r_or_h_m.push_back(geodetic ? h(g) : r(g));
    p.colat.push_back(colat(g));
    p.lon.push_back(lon(g));
  }
  return p;
}

}  // namespace

TEST_CASE("The series path equals field_E at each point's year, rotated into its NED frame") {
  const auto series = std::make_unique<dipole::igrf_series<double>>(13);  // 250 KB: the heap
  REQUIRE(series->status().ok());
  for (const bool geodetic : {false, true}) {
    INFO("geodetic " << geodetic);
    // More points than one batch chunk (512), so that the chunking is crossed.
    const points p = random_points(1100, geodetic, geodetic ? 7u : 3u);
    const std::size_t n = p.year.size();
    auto eval = std::make_unique<dipole::ned_field_evaluator>(
        *series, geodetic ? dipole::ned_kind::geodetic : dipole::ned_kind::geocentric);
    std::vector<double> B(3 * n);
    eval->field_NED_years(n, p.year.data(), p.r_or_h_m.data(), p.colat.data(), p.lon.data(),
                          B.data());
    std::size_t differ = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double st = std::sin(p.colat[k]), ct = std::cos(p.colat[k]);
      const double sp = std::sin(p.lon[k]), cp = std::cos(p.lon[k]);
      const Vector3<double> r_E =
          geodetic
              ? dipole::geocentric_from_geodetic_trig<double>(ct, st, sp, cp, p.r_or_h_m[k]).r_E
              : dipole::position_E_from_spherical<double>(p.r_or_h_m[k], p.colat[k], p.lon[k]);
      const Vector3<double> want =
          dipole::dcm_NED_E_from_trig<double>(st, ct, sp, cp) * series->field_E(p.year[k], r_E);
      for (int i = 0; i < 3; ++i) differ += B[3 * k + std::size_t(i)] != want[i];
    }
    CHECK(differ == 0);  // bit for bit: the batch kernel's documented promise
  }
}

TEST_CASE("The epoch dipole path equals the closed form of each year's dipole") {
  const points p = random_points(50, false, 11u);
  auto eval = std::make_unique<dipole::ned_field_evaluator>(dipole::ned_kind::geocentric);
  std::vector<double> B(3 * p.year.size());
  eval->field_NED_years(p.year.size(), p.year.data(), p.r_or_h_m.data(), p.colat.data(),
                        p.lon.data(), B.data());
  for (std::size_t k = 0; k < p.year.size(); ++k) {
    const auto d = dipole::make_epoch_dipole<double>(p.year[k]);
    REQUIRE(d.ok());
    const Vector3<double> r_E =
        dipole::position_E_from_spherical<double>(p.r_or_h_m[k], p.colat[k], p.lon[k]);
    const Vector3<double> want =
        dipole::dcm_NED_E<double>(p.colat[k], p.lon[k]) * d.value.vector().field_E(r_E);
    for (int i = 0; i < 3; ++i) CHECK(B[3 * k + std::size_t(i)] == want[i]);
  }
}

TEST_CASE("The epoch dipole on the ellipsoid, and its SV and gradient") {
  const points p = random_points(40, true, 13u);
  auto eval = std::make_unique<dipole::ned_field_evaluator>(dipole::ned_kind::geodetic);
  eval->want_derivatives(true, true);
  for (std::size_t k = 0; k < p.year.size(); ++k) {
    double B[3];
    eval->field_NED_years(1, &p.year[k], &p.r_or_h_m[k], &p.colat[k], &p.lon[k], B);
    const auto d = dipole::make_epoch_dipole<double>(p.year[k]);
    REQUIRE(d.ok());
    const double st = std::sin(p.colat[k]), ct = std::cos(p.colat[k]);
    const double sp = std::sin(p.lon[k]), cp = std::cos(p.lon[k]);
    // Geodetic latitude = 90 deg - the colatitude: its sine is the colatitude's cosine.
    const Vector3<double> r_E =
        dipole::geocentric_from_geodetic_trig<double>(ct, st, sp, cp, p.r_or_h_m[k]).r_E;
    const Matrix3<double> C = dipole::dcm_NED_E_from_trig<double>(st, ct, sp, cp);
    const Vector3<double> want = C * d.value.vector().field_E(r_E);
    for (int i = 0; i < 3; ++i) CHECK(B[i] == want[i]);
    // The same year is prepared: the SV is the degree-1 rates' dipole, the gradient the closed
    // form's, both in the point's geodetic NED basis.
    const dipole::ned_derivatives g = eval->derivatives(p.r_or_h_m[k], p.colat[k], p.lon[k]);
    const Vector3<double> sv = C * d.value.vector_rate_per_yr().field_E(r_E);
    const Matrix3<double> G = dipole::gradient_NED<double>(d.value.vector().gradient_E(r_E), C);
    for (int i = 0; i < 3; ++i) CHECK(g.sv_T_per_yr[i] == sv[i]);
    CHECK((g.G_T_m - G).cwiseAbs().maxCoeff() == 0.0);
  }
}

TEST_CASE("A refused year gives NaN and accepts() says so, and derivatives are the model's") {
  const auto series = std::make_unique<dipole::igrf_series<double>>(13);
  auto eval = std::make_unique<dipole::ned_field_evaluator>(*series, dipole::ned_kind::geocentric);
  CHECK(eval->accepts(2020.0));
  CHECK_FALSE(eval->accepts(1890.0));
  const double year[] = {1890.0}, r[] = {7e6}, colat[] = {1.0}, lon[] = {0.5};
  double B[3];
  eval->field_NED_years(1, year, r, colat, lon, B);
  CHECK((std::isnan(B[0]) && std::isnan(B[1]) && std::isnan(B[2])));

  // The SV and gradient at a point: the prepared model's own, in the point's NED basis.
  eval->want_derivatives(true, true);
  REQUIRE(eval->prepare(2021.25));
  const dipole::ned_derivatives d = eval->derivatives(7e6, 1.0, 0.5);
  dipole::igrf_derivative_model<double> m;
  REQUIRE(series->model_at(2021.25, m, {true, true}).ok());
  const Vector3<double> r_E = dipole::position_E_from_spherical<double>(7e6, 1.0, 0.5);
  const Matrix3<double> C = dipole::dcm_NED_E<double>(1.0, 0.5);
  const Vector3<double> sv = C * m.secular_variation_E_T_per_yr(r_E);
  const Matrix3<double> G = dipole::gradient_NED<double>(m.field_and_gradient_E(r_E).G_E, C);
  // dcm_NED_E(colat, lon) takes its own sines and cosines of the same angles: the same doubles.
  for (int i = 0; i < 3; ++i) CHECK(d.sv_T_per_yr[i] == sv[i]);
  CHECK((d.G_T_m - G).cwiseAbs().maxCoeff() == 0.0);
  // Only what was asked for: without the gradient it is NaN.
  eval->want_derivatives(true, false);
  REQUIRE(eval->prepare(2021.25));
  CHECK(std::isnan(eval->derivatives(7e6, 1.0, 0.5).G_T_m(0, 0)));
}
