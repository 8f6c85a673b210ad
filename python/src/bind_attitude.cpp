// dipole._core's attitude part (issue 30) and the SGP4 batch (issue 29): magnetometer
// calibration against the model's |B|, the Sun and the Earth's shadow, attitude from vector
// observations, and many satellites' states in one call. Thin, as module.cpp: arrays in
// (flattened and broadcast by python/dipole/_attitude.py), the library's functions with the GIL
// released, refusals as ValueError naming the Python argument and the index.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dipole/attitude_from_vectors.hpp"
#include "dipole/attitude_mekf.hpp"
#include "dipole/earth_shadow.hpp"
#include "dipole/gp_elements.hpp"
#include "dipole/instant.hpp"
#include "dipole/io/model_sets.hpp"
#include "dipole/magnetometer_calibration.hpp"
#include "dipole/sgp4.hpp"
#include "dipole/sgp4_batch.hpp"
#include "dipole/sun_direction.hpp"

namespace nb = nanobind;

namespace {

using input_rows3 = nb::ndarray<const double, nb::shape<-1, 3>, nb::c_contig, nb::device::cpu>;
using input_vector = nb::ndarray<const double, nb::ndim<1>, nb::c_contig, nb::device::cpu>;
using input_times = nb::ndarray<const std::int64_t, nb::ndim<1>, nb::c_contig, nb::device::cpu>;
using output_array = nb::ndarray<nb::numpy, double>;
using output_codes = nb::ndarray<nb::numpy, std::int32_t>;

[[noreturn]] void value_error(const std::string& message) {
  throw nb::value_error(message.c_str());
}

/// A float64 numpy array of the given shape that owns `data`.
output_array to_numpy(std::unique_ptr<double[]> data, std::initializer_list<std::size_t> shape) {
  double* raw = data.release();
  nb::capsule owner(raw, [](void* p) noexcept { delete[] static_cast<double*>(p); });
  return output_array(raw, shape, owner);
}

output_array matrix_of(const double* x, std::size_t rows, std::size_t cols) {
  auto out = std::make_unique<double[]>(rows * cols);
  for (std::size_t i = 0; i < rows * cols; ++i) out[i] = x[i];
  return to_numpy(std::move(out), {rows, cols});
}

template <int R, int C>
output_array numpy_of(const Eigen::Matrix<double, R, C>& m) {
  const Eigen::Matrix<double, R, C, (C == 1 ? Eigen::ColMajor : Eigen::RowMajor)> row = m;
  if constexpr (C == 1) {
    auto out = std::make_unique<double[]>(R);
    for (int i = 0; i < R; ++i) out[std::size_t(i)] = row[i];
    return to_numpy(std::move(out), {std::size_t(R)});
  } else {
    return matrix_of(row.data(), R, C);
  }
}

// ---- calibration -----------------------------------------------------------------------------

/// The estimate as a dict (the fields of dipole::magnetometer_calibration).
nb::dict calibration_dict(const dipole::magnetometer_calibration<double>& c) {
  nb::dict d;
  d["bias_T"] = numpy_of(c.bias_T);
  d["D"] = numpy_of(c.D);
  d["covariance"] = numpy_of(c.covariance);
  d["standard_deviations"] = numpy_of(c.standard_deviations());
  d["chi2"] = c.chi2;
  d["count"] = c.count;
  d["iterations"] = c.iterations;
  d["reciprocal_condition"] = c.reciprocal_condition;
  d["noise_sigma_T"] = c.noise_sigma_T;
  return d;
}

/// A refusal worded with the arguments' names: a reading's index names m_S_T (a bad reading)
/// or B_T (a bad magnitude).
[[noreturn]] void calibration_refused(const dipole::calibration_error& e) {
  using P = dipole::calibration_problem;
  std::string where;
  if (e.problem == P::reading_not_finite)
    where = "m_S_T[" + std::to_string(e.index) + "]: ";
  else if (e.problem == P::magnitude_not_positive)
    where = "B_T[" + std::to_string(e.index) + "]: ";
  else if (e.problem == P::noise_not_positive)
    where = "noise_sigma_T: ";
  else if (e.problem == P::too_few_readings)
    where = "m_S_T: ";
  value_error(where + dipole::message(e).text);
}

nb::dict calibrate(const input_rows3& m_S_T, const input_vector& B_T,
                   std::optional<double> noise_sigma_T, const std::string& method) {
  if (B_T.shape(0) != m_S_T.shape(0))
    value_error("m_S_T (" + std::to_string(m_S_T.shape(0)) + ", 3) and B_T (" +
                std::to_string(B_T.shape(0)) + ",): one magnitude per reading");
  const bool ellipsoid = method == "ellipsoid";
  if (!ellipsoid && method != "twostep")
    value_error("method: '" + method + "'; allowed: twostep, ellipsoid");
  if (ellipsoid && noise_sigma_T)
    value_error("noise_sigma_T: the ellipsoid fit has no noise model; allowed: None");
  const dipole::calibration_readings<double> readings{m_S_T.data(), B_T.data(), B_T.shape(0)};
  dipole::calibration_result<double> r;
  {
    nb::gil_scoped_release release;
    if (ellipsoid) {
      r = dipole::calibrate_ellipsoid_fit(readings);
    } else {
      dipole::twostep_options<double> opt;
      opt.noise_sigma_T = noise_sigma_T;
      r = dipole::calibrate_twostep(readings, opt);
    }
  }
  if (!r.ok()) calibration_refused(r.error);
  return calibration_dict(r.value);
}

/// The sequential calibration, one reading at a time.
struct calibration_filter_py {
  dipole::calibration_filter<double> filter;

  void update(const input_rows3& m_S_T, const input_vector& B_T) {
    if (B_T.shape(0) != m_S_T.shape(0))
      value_error("m_S_T (" + std::to_string(m_S_T.shape(0)) + ", 3) and B_T (" +
                  std::to_string(B_T.shape(0)) + ",): one magnitude per reading");
    const double* m = m_S_T.data();
    for (std::size_t k = 0; k < B_T.shape(0); ++k) {
      const dipole::calibration_error e =
          filter.update(dipole::Vector3<double>(m[3 * k], m[3 * k + 1], m[3 * k + 2]), B_T(k));
      if (!e.ok()) {
        dipole::calibration_error at = e;
        at.index = k;  // the index in this call's arrays, not the filter's count
        calibration_refused(at);
      }
    }
  }
};

// ---- the Sun and the shadow ------------------------------------------------------------------

nb::tuple sun_position(const input_times& unix_ns, const std::string& name) {
  const std::size_t n = unix_ns.shape(0);
  auto u = std::make_unique<double[]>(n * 3);
  auto distance = std::make_unique<double[]>(n);
  std::size_t bad = n;
  {
    nb::gil_scoped_release release;
    for (std::size_t k = 0; k < n; ++k) {
      dipole::tai_instant t;
      if (unix_ns(k) == std::numeric_limits<std::int64_t>::min() ||
          !dipole::instant_of_unix_ns(unix_ns(k), t)) {
        bad = k;
        break;
      }
      const dipole::sun_position<double> s = dipole::sun_position_gcrf<double>(t);
      for (int i = 0; i < 3; ++i) u[3 * k + std::size_t(i)] = s.u_N[i];
      distance[k] = s.distance_m;
    }
  }
  if (bad < n)
    value_error(name + "[" + std::to_string(bad) +
                "]: NaT or before 1972-01-01; allowed: UTC times from 1972 on");
  return nb::make_tuple(to_numpy(std::move(u), {n, 3}), to_numpy(std::move(distance), {n}));
}

nb::tuple shadow(const input_rows3& r_m, const input_rows3& sun_m, const std::string& model) {
  const bool conical = model == "conical";
  if (!conical && model != "cylindrical")
    value_error("model: '" + model + "'; allowed: conical, cylindrical");
  const std::size_t n = r_m.shape(0);
  if (sun_m.shape(0) != n) value_error("r_m and sun_m: one Sun position per position");
  auto lit = std::make_unique<double[]>(n);
  auto region = std::make_unique<double[]>(n);
  {
    nb::gil_scoped_release release;
    for (std::size_t k = 0; k < n; ++k) {
      const dipole::Vector3<double> r(r_m(k, 0), r_m(k, 1), r_m(k, 2));
      const dipole::Vector3<double> s(sun_m(k, 0), sun_m(k, 1), sun_m(k, 2));
      const dipole::illumination<double> il =
          conical ? dipole::conical_shadow(r, s) : dipole::cylindrical_shadow(r, s.normalized());
      lit[k] = il.lit_fraction;
      region[k] = double(static_cast<int>(il.region));
    }
  }
  return nb::make_tuple(to_numpy(std::move(lit), {n}), to_numpy(std::move(region), {n}));
}

// ---- attitude from vectors -------------------------------------------------------------------

/// `batches` problems of `count` observations each: b_B, r_N (batches * count, 3), sigma_rad
/// (batches * count). Returns q (w, x, y, z) (batches, 4), C_BN (batches, 3, 3), covariance
/// (batches, 3, 3), loss (batches,).
nb::tuple attitude(const std::string& method, const input_rows3& b_B, const input_rows3& r_N,
                   const input_vector& sigma_rad, std::size_t batches, std::size_t count) {
  const std::size_t rows = batches * count;
  if (b_B.shape(0) != rows || r_N.shape(0) != rows || sigma_rad.shape(0) != rows)
    value_error("b, r and sigma: " + std::to_string(rows) + " observations expected");
  if (method == "triad" && count != 2)
    value_error("b: " + std::to_string(count) + " observations; TRIAD takes exactly 2");
  auto q = std::make_unique<double[]>(batches * 4);
  auto C = std::make_unique<double[]>(batches * 9);
  auto P = std::make_unique<double[]>(batches * 9);
  auto loss = std::make_unique<double[]>(batches);
  std::size_t bad = batches;
  dipole::attitude_determination_error fail;
  {
    nb::gil_scoped_release release;
    std::vector<dipole::vector_observation<double>> obs(count);
    for (std::size_t j = 0; j < batches && bad == batches; ++j) {
      for (std::size_t i = 0; i < count; ++i) {
        const std::size_t k = j * count + i;
        obs[i] = {
            {b_B(k, 0), b_B(k, 1), b_B(k, 2)}, {r_N(k, 0), r_N(k, 1), r_N(k, 2)}, sigma_rad(k)};
      }
      const dipole::attitude_estimate_result<double> e =
          method == "triad"   ? dipole::triad(obs[0], obs[1])
          : method == "quest" ? dipole::quest(obs.data(), count)
                              : dipole::q_method(obs.data(), count);
      if (!e.ok()) {
        bad = j, fail = e.error;
        break;
      }
      q[4 * j] = e.value.q_BN.w(), q[4 * j + 1] = e.value.q_BN.x();
      q[4 * j + 2] = e.value.q_BN.y(), q[4 * j + 3] = e.value.q_BN.z();
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
          C[9 * j + std::size_t(3 * r + c)] = e.value.dcm_BN(r, c);
          P[9 * j + std::size_t(3 * r + c)] = e.value.covariance_rad2(r, c);
        }
      loss[j] = e.value.loss;
    }
  }
  if (bad < batches) {
    // Python words the index (the batch's and the observation's) with the arguments' names;
    // it has refused bad vectors and sigmas itself, so what is left is the geometry.
    char value[32];
    std::snprintf(value, sizeof value, "%.3g", fail.value);
    throw nb::value_error((std::to_string(bad) + "|" + std::to_string(fail.index) + "|" +
                           dipole::to_string(fail.problem) + " (smallest information eigenvalue " +
                           value + ")")
                              .c_str());
  }
  return nb::make_tuple(
      to_numpy(std::move(q), {batches, 4}), to_numpy(std::move(C), {batches, 3, 3}),
      to_numpy(std::move(P), {batches, 3, 3}), to_numpy(std::move(loss), {batches}));
}

// ---- the attitude filter ---------------------------------------------------------------------

using vec3_in = nb::ndarray<const double, nb::shape<3>, nb::c_contig, nb::device::cpu>;

dipole::Vector3<double> vec3(const vec3_in& a) { return {a(0), a(1), a(2)}; }

/// The MEKF (attitude_mekf.hpp); Python has checked the shapes and the arguments' finiteness,
/// so a refusal here is the library's (worded by to_string) after `what`.
struct mekf_py {
  dipole::attitude_mekf<double> filter;

  static void check(const dipole::mekf_error& e, const char* what) {
    if (!e.ok()) value_error(std::string(what) + ": " + dipole::to_string(e.problem));
  }
  void propagate(const vec3_in& omega_B_rad_s, double dt_s) {
    check(filter.propagate(vec3(omega_B_rad_s), dt_s), "dt_s");
  }
  void update(const vec3_in& y_B, const vec3_in& r_N, double sigma) {
    check(filter.update_vector(vec3(y_B), vec3(r_N), sigma), "r_N");
  }
};

// ---- many satellites: the SGP4 batch ----------------------------------------------------------

/// States of every set at every time, (sets, times, 3) km and km/s, through the exact batch
/// (sgp4_batch.hpp: bit for bit sgp4::propagate_s); a failing pair is NaN with its SGP4 error
/// code (sgp4_error_code, 0 = none) in the (sets, times) code array.
nb::tuple gp_states_many(const std::vector<dipole::gp_elements>& sets, const input_times& unix_ns,
                         const std::string& name) {
  const std::size_t ns = sets.size(), nt = unix_ns.shape(0), pairs = ns * nt;
  std::vector<dipole::sgp4> props;
  props.reserve(ns);
  for (std::size_t i = 0; i < ns; ++i) {
    const auto start = dipole::sgp4_elements_of(sets[i]);
    if (!start.ok())
      value_error("element_sets[" + std::to_string(i) + "]: " + dipole::message(start.error).text);
    props.emplace_back(start.value);
  }
  for (std::size_t k = 0; k < nt; ++k) {
    dipole::tai_instant t;
    if (unix_ns(k) == std::numeric_limits<std::int64_t>::min() ||
        !dipole::instant_of_unix_ns(unix_ns(k), t))
      value_error(name + "[" + std::to_string(k) +
                  "]: NaT or before 1972-01-01; allowed: UTC times from 1972 on");
  }
  auto r = std::make_unique<double[]>(pairs * 3);
  auto v = std::make_unique<double[]>(pairs * 3);
  auto codes = std::make_unique<std::int32_t[]>(pairs);
  {
    nb::gil_scoped_release release;
    std::vector<const dipole::sgp4*> sat(pairs);
    std::vector<double> seconds(pairs), soa(pairs * 6);
    std::vector<dipole::sgp4_error> err(pairs);
    for (std::size_t i = 0; i < ns; ++i)
      for (std::size_t k = 0; k < nt; ++k) {
        sat[i * nt + k] = &props[i];
        // UTC days of 86400 s from the epoch, as Satellite.states (module.cpp's gp_states) counts.
        seconds[i * nt + k] = dipole::seconds_since_epoch_of_unix_ns(sets[i], unix_ns(k));
      }
    double* s = soa.data();
    const dipole::sgp4_batch_output out{
        s, s + pairs, s + 2 * pairs, s + 3 * pairs, s + 4 * pairs, s + 5 * pairs, err.data()};
    dipole::sgp4_propagate_batch(pairs, sat.data(), seconds.data(), out);
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t p = 0; p < pairs; ++p) {
      const bool good = err[p].ok();
      codes[p] = static_cast<std::int32_t>(err[p].problem);
      for (std::size_t c = 0; c < 3; ++c) {
        r[3 * p + c] = good ? s[c * pairs + p] / 1000.0 : nan;
        v[3 * p + c] = good ? s[(3 + c) * pairs + p] / 1000.0 : nan;
      }
    }
  }
  nb::capsule owner(codes.get(), [](void* p) noexcept { delete[] static_cast<std::int32_t*>(p); });
  std::int32_t* raw_codes = codes.release();
  return nb::make_tuple(to_numpy(std::move(r), {ns, nt, 3}), to_numpy(std::move(v), {ns, nt, 3}),
                        output_codes(raw_codes, {ns, nt}, owner));
}

}  // namespace

void bind_attitude(nb::module_& m) {
  m.def("calibrate", &calibrate, nb::arg("m_S_T"), nb::arg("B_T"), nb::arg("noise_sigma_T").none(),
        nb::arg("method"));
  nb::class_<calibration_filter_py>(m, "CalibrationFilterCore")
      .def(
          "__init__",
          [](calibration_filter_py* self, double noise_sigma_T, double bias_sigma_T, double D_sigma,
             double scale_T, double bias_process_T2, double D_process) {
            new (self) calibration_filter_py{dipole::calibration_filter<double>(
                noise_sigma_T, bias_sigma_T, D_sigma, scale_T, bias_process_T2, D_process)};
          },
          nb::arg("noise_sigma_T"), nb::arg("bias_sigma_T"), nb::arg("D_sigma"), nb::arg("scale_T"),
          nb::arg("bias_process_T2"), nb::arg("D_process"))
      .def("update", &calibration_filter_py::update, nb::arg("m_S_T"), nb::arg("B_T"))
      .def("estimate",
           [](const calibration_filter_py& self) {
             return calibration_dict(self.filter.estimate());
           })
      .def_prop_ro("count", [](const calibration_filter_py& self) { return self.filter.count(); });
  using input_p6 = nb::ndarray<const double, nb::shape<6, 6>, nb::c_contig, nb::device::cpu>;
  nb::class_<mekf_py>(m, "MEKFCore")
      .def(
          "__init__",
          [](mekf_py* self,
             const nb::ndarray<const double, nb::shape<4>, nb::c_contig, nb::device::cpu>& q_wxyz,
             const vec3_in& bias_rad_s, const input_p6& P, double arw, double brw) {
            Eigen::Matrix<double, 6, 6> Pm;
            for (int i = 0; i < 6; ++i)
              for (int j = 0; j < 6; ++j) Pm(i, j) = P(std::size_t(i), std::size_t(j));
            const auto built = dipole::make_attitude_mekf<double>(
                Eigen::Quaternion<double>(q_wxyz(0), q_wxyz(1), q_wxyz(2), q_wxyz(3)),
                vec3(bias_rad_s), Pm, dipole::gyro_noise<double>{arw, brw});
            mekf_py::check(built.error, "covariance");
            new (self) mekf_py{built.value};
          },
          nb::arg("q_wxyz"), nb::arg("bias_rad_s"), nb::arg("covariance"), nb::arg("arw"),
          nb::arg("brw"))
      .def("propagate", &mekf_py::propagate, nb::arg("omega_B_rad_s"), nb::arg("dt_s"))
      .def("update", &mekf_py::update, nb::arg("y_B"), nb::arg("r_N"), nb::arg("sigma"))
      .def("q_wxyz",
           [](const mekf_py& self) {
             const Eigen::Quaternion<double>& q = self.filter.q_BN();
             return numpy_of(Eigen::Matrix<double, 4, 1>(q.w(), q.x(), q.y(), q.z()));
           })
      .def("bias_rad_s", [](const mekf_py& self) { return numpy_of(self.filter.bias_rad_s()); })
      .def("covariance", [](const mekf_py& self) { return numpy_of(self.filter.covariance()); });
  m.def("sun_position", &sun_position, nb::arg("unix_ns"), nb::arg("name"));
  m.def("shadow", &shadow, nb::arg("r_m"), nb::arg("sun_m"), nb::arg("model"));
  m.def("attitude", &attitude, nb::arg("method"), nb::arg("b_B"), nb::arg("r_N"),
        nb::arg("sigma_rad"), nb::arg("batches"), nb::arg("count"));
  // The built-in model words of field() and gradient() (Python adds the file-backed wmmhr).
  m.def("model_words", [] {
    std::vector<std::string> words;
    for (const auto& n : dipole::io::model_kind_names) words.emplace_back(n.name);
    return words;
  });
  m.def("gp_states_many", &gp_states_many, nb::arg("element_sets"), nb::arg("unix_ns"),
        nb::arg("name"));
}
