#pragma once
// dipole-csv --compare: how far centred dipoles are from the IGRF along the orbit, as a
// Markdown table, and optionally the per-sample errors as CSV.

#include <cmath>
#include <cstdio>
#include <string>

#include "csv_writer.hpp"
#include "dipole/dipole.hpp"
#include "strict_number.hpp"

namespace dipole::app {

/// One row of the table: a dipole and its errors against the IGRF.
struct compared_dipole {
  std::string name;
  orbit_params<double> params;
  dipole_igrf_comparison<double> errors;
};

inline std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

/// The report: the orbit, the IGRF model, then one table row per dipole.
inline std::string compare_table(const orbit_params<double>& orbit, const igrf_model<double>& igrf,
                                 double t0, double dt, std::int64_t samples,
                                 const compared_dipole* rows, std::size_t count) {
  const double deg = 180 / double(constants::pi);
  const double nT = double(constants::nanotesla_per_tesla);
  std::string s = "Centred dipoles against IGRF-14 (degree " + std::to_string(igrf.max_degree()) +
                  ", epoch " + fixed(igrf.decimal_year(), 2) + ") along the orbit:\n";
  s += "i = " + shortest(orbit.inclination_rad * deg) +
       " deg, r0 = " + shortest(orbit.radius_m / 1000) + " km, RAAN " +
       shortest(orbit.raan_rad * deg) + " deg, u0 " + shortest(orbit.arg_lat0_rad * deg) +
       " deg, GMST0 " + shortest(orbit.gmst0_rad * deg) + " deg; " + std::to_string(samples) +
       " samples, t = " + shortest(t0) + " ... " + shortest(t0 + double(samples - 1) * dt) +
       " s.\n\n";
  s += "| dipole | Me (Wb m) | tilt (deg) | pole lon (deg) | direction RMS (deg) | direction max "
       "(deg) | \\|B\\| RMS (nT) | \\|B\\| max (nT) | \\|B\\| RMS (%) | \\|B\\| max (%) |\n";
  s += "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (std::size_t k = 0; k < count; ++k) {
    const compared_dipole& r = rows[k];
    const auto& e = r.errors;
    char me[32];
    std::snprintf(me, sizeof me, "%.4g", r.params.moment_Wbm);
    s += "| " + r.name + " | " + me + " | " + fixed(r.params.tilt_rad * deg, 2) + " | " +
         fixed(r.params.pole_lon_rad * deg, 2) + " | " + fixed(e.rms_angle_rad * deg, 2) + " | " +
         fixed(e.max_angle_rad * deg, 2) + " | " + fixed(e.rms_magnitude_T * nT, 0) + " | " +
         fixed(e.max_magnitude_T * nT, 0) + " | " + fixed(100 * e.rms_magnitude_rel, 1) + " | " +
         fixed(100 * e.max_magnitude_rel, 1) + " |\n";
  }
  return s;
}

/// The per-sample errors of each dipole: t_s, then per dipole its angle to the IGRF field [deg]
/// and |B_dipole| - |B_igrf| [nT], then |B_igrf| [nT]. Returns 0 or a write errno.
inline int write_compare_series(int fd, const igrf_model<double>& igrf, double t0, double dt,
                                std::int64_t samples, const compared_dipole* rows,
                                std::size_t count) {
  const double deg = 180 / double(constants::pi);
  const double nT = double(constants::nanotesla_per_tesla);
  csv_writer out(fd);
  std::string header = "t_s";
  for (std::size_t k = 0; k < count; ++k)
    header += ",angle_" + std::to_string(k + 1) + "_deg,dF_" + std::to_string(k + 1) + "_nT";
  header += ",F_igrf_nT\n";
  out.reserve(header.size());
  out.text(header);
  std::vector<orbit_field_model<double>> models;
  for (std::size_t k = 0; k < count; ++k) models.emplace_back(rows[k].params);
  std::vector<double> values(2 * count + 2);
  for (std::int64_t i = 0; i < samples; ++i) {
    const double t = t0 + double(i) * dt;
    const Vector3<double> B_i = igrf_field_O(rows[0].params, igrf, t);
    values[0] = t;
    for (std::size_t k = 0; k < count; ++k) {
      const Vector3<double> B_d = models[k].field_O(t);
      values[1 + 2 * k] = std::atan2(B_d.cross(B_i).norm(), B_d.dot(B_i)) * deg;
      values[2 + 2 * k] = (B_d.norm() - B_i.norm()) * nT;
    }
    values[values.size() - 1] = B_i.norm() * nT;
    if (!out.row(values.data(), values.size())) return out.error();
  }
  return out.flush() ? 0 : out.error();
}

}  // namespace dipole::app
