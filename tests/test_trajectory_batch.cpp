// field_along_trajectory_batch (include/dipole/trajectory_field.hpp) against the one-sample
// field_along_trajectory, whose frames and field the app tests check against ERFA and
// GeographicLib: every sample the same, errors included, for every input and output frame, the
// IGRF and WMM adapters (the series batch) and the dipole (field_E point by point).
#include <cmath>
#include <cstddef>
#include <memory>
#include <random>
#include <vector>

#include "dipole/trajectory_field.hpp"
#include "dipole/trajectory_models.hpp"
#include "support/catch.hpp"
#include "support/igrf_tolerance.hpp"

using namespace dipole;

namespace {

using test::may_fuse;

template <class S>
struct samples {
  std::vector<julian_date> utc;
  std::vector<Vector3<S>> r, v;
  std::vector<state_frame> frame;
};

/// A day of LEO-like states every 97 s from `start`, in rotating input frames, with a
/// non-finite state, a refused instant and, if `late`, instants past the model's validity
/// mixed in.
template <class S>
samples<S> make_samples(const julian_date& start, std::size_t count, bool late) {
  samples<S> s;
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const state_frame frames[] = {state_frame::gcrf, state_frame::eme2000, state_frame::teme,
                                state_frame::itrf};
  for (std::size_t k = 0; k < count; ++k) {
    julian_date t{start.jd1, start.jd2 + 97.0 * double(k) / 86400.0};
    if (late && k % 11 == 3) t.jd2 += 20.0 * 365.25;  // decades past any model's validity
    if (k % 29 == 7) t.jd2 = std::nan("");            // refused: not a date
    Vector3<double> r(u(rng), u(rng), u(rng)), v(u(rng), u(rng), u(rng));
    r = r.normalized() * (6.771e6 + 1e5 * u(rng));
    v = (v - v.dot(r) / r.squaredNorm() * r).normalized() * 7.6e3;
    if (k % 31 == 5) r[1] = std::nan("");  // refused: not a state
    s.utc.push_back(t);
    s.r.push_back(r.cast<S>());
    s.v.push_back(v.cast<S>());
    s.frame.push_back(frames[k % 4]);
  }
  return s;
}

template <class S, class Model>
void check_batch(const Model& model, const samples<S>& s, const earth_orientation_inputs& eo) {
  const field_frame outs[] = {field_frame::gcrf, field_frame::teme, field_frame::itrf,
                              field_frame::ned, field_frame::orbit};
  for (const field_frame out_frame : outs) {
    INFO("output frame " << int(out_frame));
    for (const std::size_t n : {std::size_t(0), std::size_t(1), std::size_t(33), s.utc.size()}) {
      INFO("count " << n);
      std::vector<trajectory_field_sample<S>> got(n + 1);
      got[n].decimal_year = -1.0;  // a sentinel past count
      field_along_trajectory_batch<S>(model, n, s.utc.data(), s.r.data(), s.v.data(),
                                      s.frame.data(), out_frame, eo, got.data());
      std::size_t mismatches = 0, errors = 0;
      for (std::size_t k = 0; k < n; ++k) {
        const trajectory_field_sample<S> one = field_along_trajectory<S>(
            model, s.utc[k], s.r[k], s.v[k], s.frame[k], out_frame, false, eo);
        const trajectory_field_sample<S>& b = got[k];
        if (!one.ok()) {
          ++errors;
          if (b.error.problem != one.error.problem || b.ok()) ++mismatches;
          continue;
        }
        if (!b.ok() || b.decimal_year != one.decimal_year || !(b.r_itrf_m == one.r_itrf_m) ||
            !(b.v_itrf_m_s == one.v_itrf_m_s) || !b.dB_dt_T_s.array().isNaN().all())
          ++mismatches;
        // The field: the same sums and frames (bit for bit), unless a build may fuse; then
        // the two syntheses' bound of tests/test_igrf_batch.cpp, 2 x (2 x 32 + 8) eps, with
        // the rotation's few roundings inside it.
        const S bound =
            may_fuse ? S(144) * std::numeric_limits<S>::epsilon() * one.B_T.norm() : S(0);
        if (!((b.B_T - one.B_T).norm() <= bound)) ++mismatches;
      }
      CHECK(mismatches == 0);
      if (n == s.utc.size()) CHECK(errors > 0);  // the refusals were reached
      CHECK(got[n].decimal_year == -1.0);        // nothing written past count
    }
  }
}

}  // namespace

TEMPLATE_TEST_CASE("the trajectory batch gives field_along_trajectory's samples",
                   "[trajectory][batch]", float, double) {
  using S = TestType;
  const auto start = utc_to_julian_date(utc_civil{2025, 3, 1, 0, 0, 0.0});
  REQUIRE(start.ok());
  const earth_orientation_inputs eo{0.1, {1e-6, 2e-6}};
  const samples<S> s = make_samples<S>(start.value, 300, true);
  SECTION("IGRF through the series batch") {
    const auto series = std::make_unique<igrf_series<S>>(13);  // ~250 KB: not on the stack
    check_batch(trajectory_igrf_model<S>(*series), s, eo);
  }
  SECTION("WMM2025 through the series batch") {
    const auto series = std::make_unique<igrf_series<S>>(12, wmm2025);
    check_batch(trajectory_wmm_model<S>(*series), s, eo);
  }
  SECTION("the dipole, point by point") { check_batch(trajectory_dipole_model<S>(), s, eo); }
}
