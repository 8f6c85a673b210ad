#pragma once
// dipole-csv --compare: how far centred dipoles are from the IGRF along the orbit, as a
// Markdown table, and optionally the per-sample errors as CSV. The compared model is any
// Earth-fixed model with field_E, max_degree() and decimal_year(): a built-in set's igrf_model
// (degree <= 13) or a run-time sh_model (a file's, WMMHR2025's degree 133).

#include <cmath>
#include <cstdio>
#include <string>

#include "dipole/dipole.hpp"
#include "dipole/igrf_compare.hpp"
#include "dipole/io/csv_writer.hpp"
#include "dipole/io/strict_number.hpp"

namespace dipole::io {

/// One row of the table: a dipole and its errors against the IGRF.
struct compared_dipole {
  std::string name;
  orbit_params<double> params;
  dipole_igrf_comparison<double> errors;
};

std::string fixed(double v, int digits);

/// The report: the orbit, the compared model, then one table row per dipole.
template <class Model>
std::string compare_table(const orbit_params<double>& orbit, const Model& model, double t0,
                          double dt, std::int64_t samples, const compared_dipole* rows,
                          std::size_t count, const std::string& model_name = igrf14.display_name) {
  const double deg = 180 / double(constants::pi);
  const double nT = double(constants::nanotesla_per_tesla);
  std::string s = "Centred dipoles against " + model_name + " (degree " +
                  std::to_string(model.max_degree()) + ", epoch " + fixed(model.decimal_year(), 2) +
                  ") along the orbit:\n";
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

/// Compares every dipole of rows[0 .. count) with `model` (igrf_model<double> or
/// sh_model<double>) along their common orbit (that of rows[0].params) in one pass: the field is computed once per sample and each dipole's
/// errors once (dipole_igrf_accumulator), into rows[k].errors and, if series_fd >= 0, into the
/// per-sample CSV: t_s, then per dipole its angle to the IGRF field [deg] and
/// |B_dipole| - |B_igrf| [nT], then |B_igrf| [nT]. Returns 0 or a write errno.
template <class Model>
int compare_dipoles(const Model& model, double t0, double dt, std::int64_t samples,
                    compared_dipole* rows, std::size_t count, int series_fd) {
  const double deg = 180 / double(constants::pi);
  const double nT = double(constants::nanotesla_per_tesla);
  const bool series = series_fd >= 0;
  csv_writer out(series_fd, series ? std::size_t(1) << 20 : 1);  // unused without a series
  if (series) {
    std::string header = "t_s";
    for (std::size_t k = 0; k < count; ++k)
      header += ",angle_" + std::to_string(k + 1) + "_deg,dF_" + std::to_string(k + 1) + "_nT";
    header += ",F_igrf_nT\n";
    out.reserve(header.size());
    out.text(header);
  }
  std::vector<orbit_field_model<double>> models;
  std::vector<dipole_igrf_accumulator<double>> stats(count);
  for (std::size_t k = 0; k < count; ++k) models.emplace_back(rows[k].params);
  std::vector<double> values(2 * count + 2);
  for (std::int64_t i = 0; i < samples; ++i) {
    const double t = t0 + double(i) * dt;
    const Vector3<double> B_i = model_field_O(rows[0].params, model, t);
    values[0] = t;
    double F_igrf_T = 0;
    for (std::size_t k = 0; k < count; ++k) {
      const dipole_igrf_sample<double> e = stats[k].add(t, models[k].field_O(t), B_i);
      values[1 + 2 * k] = e.angle_rad * deg;
      values[2 + 2 * k] = e.magnitude_T * nT;
      F_igrf_T = e.igrf_norm_T;
    }
    values[values.size() - 1] = F_igrf_T * nT;
    if (series && !out.row(values.data(), values.size())) return out.error();
  }
  for (std::size_t k = 0; k < count; ++k) rows[k].errors = stats[k].result();
  return !series || out.flush() ? 0 : out.error();
}

}  // namespace dipole::io
