// dipole-csv and dipole-track --model-file: a built-in set's own file (IGRF-14's table, WMM2025's
// .COF) gives the built-in model's output byte for byte (rows, rates, frames, --compare,
// truncation); a file of degree 133 (WMMHR2025) runs through the run-time model, whose
// piecewise-linear time rule along a track (trajectory_sh_model: B(T_k) + (t - T_k) dB/dt) is
// checked against a model folded at the sample's own year; every refusal is exit 2 with one line
// naming the flag.
#include <cmath>
#include <string>
#include <vector>

#include "dipole/igrf_series.hpp"
#include "dipole/io/sh_coefficient_file.hpp"
#include "dipole/orbit_rows.hpp"
#include "dipole/sh_model.hpp"
#include "dipole/trajectory_models.hpp"
#include "support/catch.hpp"
#include "support/numbers.hpp"
#include "support/run_process.hpp"

#ifndef DIPOLE_CSV_PATH
#error "DIPOLE_CSV_PATH must name the dipole-csv binary"
#endif
#ifndef DIPOLE_TRACK_EXE
#error "DIPOLE_TRACK_EXE must name the dipole-track binary"
#endif
#ifndef DIPOLE_FIELD_EXE
#error "DIPOLE_FIELD_EXE must name the dipole-field binary"
#endif
#ifndef DIPOLE_DATA_DIR
#error "DIPOLE_DATA_DIR must name data/"
#endif

namespace test_model_file_tools {

using dipole::test::process_result;
using dipole::test::run_process;

namespace {

const std::string data = DIPOLE_DATA_DIR;
const std::string tle = std::string(DIPOLE_TEST_DATA_DIR) + "/tle_track_sets.tle";

void expect_same(const char* exe, std::vector<std::string> built_in,
                 std::vector<std::string> from_file) {
  const process_result a = run_process(exe, built_in, "");
  const process_result b = run_process(exe, from_file, "");
  INFO(a.err);
  INFO(b.err);
  REQUIRE(a.status == 0);
  CHECK(b.status == 0);
  CHECK(a.out.size() > 100);
  CHECK(a.out == b.out);
  CHECK(a.err == b.err);
}

void expect_refused(const char* exe, const char* program, const std::vector<std::string>& args,
                    const std::string& what) {
  const process_result r = run_process(exe, args, "");
  INFO(r.err);
  CHECK(r.status == 2);
  CHECK(r.err.find(what) != std::string::npos);
  CHECK(r.err.find(std::string(program) + ": ") == 0);
  CHECK(r.out.empty());
}

std::vector<std::string> plus(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

TEST_CASE("dipole-csv --model-file of a built-in set's file is the built-in model, byte for byte",
          "[model_file][tools]") {
  const std::string igrf = data + "/igrf14coeffs.txt", wmm = data + "/WMM2025.COF";
  const std::vector<std::string> base = {"--samples", "300", "--dt", "7"};
  for (const std::vector<std::string>& extra : {std::vector<std::string>{},
                                                {"--frame", "ecef", "--rate"},
                                                {"--frame", "eci", "--epoch", "1987.3"},
                                                {"--max-degree", "4", "--rate"},
                                                {"--epoch", "2032.5"}}) {  // warned after 2030
    expect_same(DIPOLE_CSV_PATH, plus(plus(base, extra), {"--model", "igrf"}),
                plus(plus(base, extra), {"--model-file", igrf}));
  }
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{}, {"--frame", "ecef", "--rate", "--epoch", "2029.9"}})
    expect_same(DIPOLE_CSV_PATH, plus(plus(base, extra), {"--model", "wmm"}),
                plus(plus(base, extra), {"--model-file", wmm}));
  // --compare: the file is the compared model (its name in the table is the built-in one's).
  expect_same(DIPOLE_CSV_PATH, plus(base, {"--compare", "--epoch", "1990.5"}),
              plus(base, {"--compare", "--epoch", "1990.5", "--model-file", igrf}));
  expect_same(DIPOLE_CSV_PATH, plus(base, {"--compare", "--compare-model", "wmm"}),
              plus(base, {"--compare", "--model-file", wmm}));
}

TEST_CASE("dipole-track --model-file of a built-in set's file is the built-in model, byte for byte",
          "[model_file][tools]") {
  const std::vector<std::string> base = {
      "--tle", tle, "--start", "2026-01-01T00:00:00Z", "--stop", "2026-01-01T00:30:00Z"};
  for (const std::vector<std::string>& extra : {std::vector<std::string>{},
                                                {"--frame", "ned", "--rate"},
                                                {"--frame", "gcrf", "--max-degree", "3"}}) {
    expect_same(DIPOLE_TRACK_EXE, plus(plus(base, extra), {"--model", "igrf"}),
                plus(plus(base, extra), {"--model-file", data + "/igrf14coeffs.txt"}));
    expect_same(DIPOLE_TRACK_EXE, plus(plus(base, extra), {"--model", "wmm"}),
                plus(plus(base, extra), {"--model-file", data + "/WMM2025.COF"}));
  }
}

TEST_CASE("dipole-csv and dipole-track --model-file of degree 133 run and refuse the rate",
          "[model_file][tools]") {
  const std::string hr = data + "/WMMHR2025.COF";
  const process_result c =
      run_process(DIPOLE_CSV_PATH, {"--samples", "20", "--model-file", hr}, "");
  INFO(c.err);
  CHECK(c.status == 0);
  const process_result t =
      run_process(DIPOLE_TRACK_EXE,
                  {"--tle", tle, "--start", "2026-01-01T00:00:00Z", "--stop",
                   "2026-01-01T00:05:00Z", "--model-file", hr, "--frame", "ned"},
                  "");
  INFO(t.err);
  CHECK(t.status == 0);
  CHECK(t.out.find("nan") == std::string::npos);
  // The field differs from WMM2025's (the crustal field), by less than 1 % in LEO.
  const process_result w = run_process(DIPOLE_TRACK_EXE,
                                       {"--tle", tle, "--start", "2026-01-01T00:00:00Z", "--stop",
                                        "2026-01-01T00:05:00Z", "--model", "wmm", "--frame", "ned"},
                                       "");
  CHECK(w.status == 0);
  CHECK(w.out != t.out);

  for (const char* exe : {DIPOLE_CSV_PATH, DIPOLE_TRACK_EXE}) {  // the rate at degree 133
    const bool csv = exe == std::string(DIPOLE_CSV_PATH);
    const std::vector<std::string> args =
        csv ? std::vector<std::string>{"--samples", "3", "--model-file", hr, "--rate"}
            : std::vector<std::string>{"--tle",        tle,
                                       "--start",      "2026-01-01T00:00:00Z",
                                       "--stop",       "2026-01-01T00:01:00Z",
                                       "--model-file", hr,
                                       "--rate"};
    const process_result r = run_process(exe, args, "");
    CHECK(r.status == 0);
    CHECK(r.out.find("nan") == std::string::npos);
  }
  // --compare at degree 133 runs (its numbers: test_compare_columns.cpp against GeographicLib).
  const process_result cmp =
      run_process(DIPOLE_CSV_PATH, {"--samples", "20", "--model-file", hr, "--compare"}, "");
  INFO(cmp.err);
  CHECK(cmp.status == 0);
  CHECK(cmp.out.find("against WMMHR2025 (degree 133, epoch 2025.00)") != std::string::npos);
  expect_refused(DIPOLE_CSV_PATH, "dipole-csv",
                 {"--model-file", hr, "--compare", "--epoch", "2024.5"}, "--epoch 2024.5: ");
  expect_refused(DIPOLE_CSV_PATH, "dipole-csv", {"--model-file", hr, "--model", "igrf"},
                 "--model-file and --model: allowed: one of them");
  expect_refused(DIPOLE_CSV_PATH, "dipole-csv",
                 {"--model-file", hr, "--compare", "--compare-model", "wmm"},
                 "--compare-model and --model-file: allowed: one of them");
  expect_refused(DIPOLE_CSV_PATH, "dipole-csv", {"--model-file", hr, "--epoch", "2030.5"},
                 "--epoch 2030.5: ");
  expect_refused(DIPOLE_CSV_PATH, "dipole-csv",
                 {"--model-file", data + "/WMM2025.COF", "--max-degree", "13"},
                 "--max-degree 13: max_degree must be in [1, the set's degree]; allowed: [1, 12] "
                 "for WMM2025");
  expect_refused(DIPOLE_CSV_PATH, "dipole-csv", {"--max-degree", "14", "--model", "igrf"},
                 "allowed: [1, 13] for IGRF-14");
  expect_refused(DIPOLE_CSV_PATH, "dipole-csv", {"--model-file", "/nonexistent/x.cof"},
                 "/nonexistent/x.cof: cannot open");
  const std::vector<std::string> track = {"--tle", tle, "--start", "2026-01-01T00:00:00Z"};
  expect_refused(DIPOLE_TRACK_EXE, "dipole-track",
                 plus(track, {"--model-file", hr, "--model", "wmm"}),
                 "--model-file and --model: allowed: one of them");
  expect_refused(
      DIPOLE_TRACK_EXE, "dipole-track", plus(track, {"--model-file", hr, "--max-degree", "134"}),
      "--max-degree 134: max_degree must be in [1, the set's degree]; allowed: [1, 133]");
  expect_refused(DIPOLE_TRACK_EXE, "dipole-track",
                 {"--tle", tle, "--start", "2031-01-01T00:00:00Z", "--model-file", hr},
                 "is outside the " + hr + " model's validity, 2025 to 2030");
  expect_refused(DIPOLE_TRACK_EXE, "dipole-track",
                 plus(track, {"--states-only", "--model-file", hr}),
                 "--model-file applies to the field");
}

TEST_CASE("trajectory_sh_model: B(T_k) + (t - T_k) dB/dt is the model folded at t",
          "[model_file][tools]") {
  // WMMHR2025 (one epoch and its SV, degree 133) and IGRF-14's table (26 epochs, read as a
  // run-time set): the adapter against make_sh_model at the year, at points in LEO.
  dipole::sh_coefficient_table hr;
  std::string why;
  REQUIRE(dipole::io::read_sh_coefficient_file(data + "/WMMHR2025.COF", hr, why));
  dipole::sh_coefficient_table igrf;
  REQUIRE(dipole::io::read_sh_coefficient_file(data + "/igrf14coeffs.txt", igrf, why));
  for (const dipole::sh_coefficient_table* t : {&hr, &igrf}) {
    const dipole::igrf_coefficient_set& set = t->set();
    std::vector<dipole::sh_model<double>> epochs(static_cast<std::size_t>(set.num_epochs));
    for (int k = 0; k < set.num_epochs; ++k)
      REQUIRE(epochs[static_cast<std::size_t>(k)]
                  .rebuild(set.first_year() + k * set.epoch_step_years, set)
                  .ok());
    const dipole::trajectory_sh_model<double> adapter(epochs.data(), set);
    for (const double year : {2025.0, 2026.37, 2029.99, set.first_year() + 0.4}) {
      if (!adapter.check(year).ok()) continue;
      const dipole::sh_model_result<double> m = dipole::make_sh_model<double>(year, set);
      REQUIRE(m.ok());
      for (const dipole::Vector3<double>& r :
           {dipole::Vector3<double>(6771e3, 0, 0), dipole::Vector3<double>(1e6, -4e6, 5.2e6),
            dipole::Vector3<double>(0, 0, 6800e3)}) {
        const dipole::Vector3<double> a = adapter.field_E(year, r), b = m.value.field_E(r);
        // Two syntheses of the same linear function of t (the coefficients are linear on a
        // segment), each within igrf_model's 32 eps |B| at degree 13, scaled by N / 13 for the
        // longer sums, plus the multiply-add: 2 x 32 max(1, N / 13) eps |B| + 4 eps |B|.
        using dipole::test::numbers::eps;
        const double scale = std::fmax(1.0, set.max_degree / 13.0);
        CHECK((a - b).norm() <= (64.0 * scale + 4.0) * eps * b.norm());
      }
    }
  }
}

TEST_CASE("trajectory_sh_model's rate at degree 133 is the time derivative of its field",
          "[model_file][tools]") {
  // WMMHR2025 along a straight ECEF track in LEO, the year moving with t: the adapter's
  // dB/dt = (G(T_k) + (t - T_k) dG/dt) v + dB/dt|SV against the central difference
  // (f(t + h) - f(t - h)) / 2h of its own field_E(year(t), r0 + v t).
  dipole::sh_coefficient_table hr;
  std::string why;
  REQUIRE(dipole::io::read_sh_coefficient_file(data + "/WMMHR2025.COF", hr, why));
  const dipole::igrf_coefficient_set& set = hr.set();
  dipole::sh_model<double> epoch;
  REQUIRE(epoch.rebuild(set.first_year(), set).ok());
  const dipole::trajectory_sh_model<double> adapter(&epoch, set);
  using dipole::test::numbers::eps;
  const double year0 = 2027.3;
  const double s_per_yr = dipole::detail::seconds_in_decimal_year(year0);
  const dipole::Vector3<double> r0s[] = {
      {6771e3, 0, 0}, {1e6, -4e6, 5.2e6}, {0, 0, 6800e3}, {-3e6, 2e6, -5.6e6}};
  const dipole::Vector3<double> v(1200.0, 7300.0, -1800.0);  // |v| 7.6 km/s, as in LEO
  for (const dipole::Vector3<double>& r0 : r0s) {
    const auto f = [&](double t) {
      return adapter.field_E(year0 + t / s_per_yr, dipole::Vector3<double>(r0 + t * v));
    };
    const dipole::field_and_rate<double> got = adapter.field_and_rate_E(year0, r0, v);
    CHECK(got.B_E == adapter.field_E(year0, r0));
    // Truncation: h^2/6 |f'''|, |f'''| from the third difference at H = 20 s (its own error
    // O(H^2 f^(5)), a few per cent here), taken twice. Rounding: each field_E within
    // (64 N/13 + 4) eps |B| (the test above), so 2 of them over 2h: (64 N/13 + 4) eps |B| / h.
    const double H = 20.0, h = 0.02;
    const dipole::Vector3<double> d3 =
        (f(2 * H) - 2.0 * f(H) + 2.0 * f(-H) - f(-2 * H)) / (2 * H * H * H);
    const double rounding = (64.0 * set.max_degree / 13.0 + 4.0) * eps * got.B_E.norm() / h;
    const double bound = h * h / 6.0 * 2.0 * d3.norm() + rounding;
    const dipole::Vector3<double> diff = (f(h) - f(-h)) / (2 * h);
    INFO("rate " << got.dB_E_dt_T_s.norm() << " T/s, off " << (got.dB_E_dt_T_s - diff).norm()
                 << ", bound " << bound << ", rounding " << rounding);
    CHECK((got.dB_E_dt_T_s - diff).norm() <= bound);
    // The bound is tight enough to see the secular variation's part (~100 nT/yr, 3e-15 T/s):
    // the rate without it is refused.
    const dipole::Vector3<double> sv = epoch.field_and_rate_E(r0).dB_dt_E / s_per_yr;
    INFO("SV " << sv.norm() << " T/s");
    CHECK((got.dB_E_dt_T_s - sv - diff).norm() > bound);
  }
}

TEST_CASE("the run-time model's rate at degree 13 is the built-in path's", "[model_file][tools]") {
  // IGRF-14's table read at run time, forced through the run-time model (the programs take the
  // series for it), against the compiled-in model: dipole-csv's rows with the rate
  // (igrf_rows) and dipole-track's adapter (trajectory_sh_model against the series').
  dipole::sh_coefficient_table igrf;
  std::string why;
  REQUIRE(dipole::io::read_sh_coefficient_file(data + "/igrf14coeffs.txt", igrf, why));
  const dipole::igrf_coefficient_set& set = igrf.set();
  using dipole::test::numbers::eps;
  {
    const double year = 2026.5;
    dipole::sh_model<double> sh;
    REQUIRE(sh.rebuild(year, 13, set).ok());
    const auto built = dipole::make_igrf_derivative_model<double>(year, 13);
    REQUIRE(built.ok());
    dipole::orbit_params<double> p = dipole::report_case<double>();
    p.inclination_rad = 1.2;
    for (const dipole::orbit_row_frame frame :
         {dipole::orbit_row_frame::orbit, dipole::orbit_row_frame::eci,
          dipole::orbit_row_frame::ecef}) {
      const dipole::igrf_rows a(p, sh, frame, true), b(p, built, frame, true);
      REQUIRE(a.columns() == 10);
      for (const double t : {0.0, 1234.5, 5e5}) {
        double ra[10], rb[10];
        a.fill(t, ra);
        b.fill(t, rb);
        // The same folds and sums on the same layout (sh_fold_gradient, sh_synthesise_gradient_E
        // at storage degree 13): equal to the bit on a build without FMA contraction; 4 eps of
        // each value's row scale allows a contracted build.
        for (int c = 0; c < 10; ++c) {
          const double scale = c >= 7   ? std::fabs(rb[7]) + std::fabs(rb[8]) + std::fabs(rb[9])
                               : c >= 4 ? 1.0
                                        : std::fabs(rb[1]) + std::fabs(rb[2]) + std::fabs(rb[3]);
          CHECK(std::fabs(ra[c] - rb[c]) <= 4.0 * eps * (c == 0 ? std::fabs(t) : scale));
        }
      }
    }
  }
  std::vector<dipole::sh_model<double>> epochs(static_cast<std::size_t>(set.num_epochs));
  for (int k = 0; k < set.num_epochs; ++k)
    REQUIRE(epochs[static_cast<std::size_t>(k)]
                .rebuild(set.first_year() + k * set.epoch_step_years, set)
                .ok());
  const dipole::trajectory_sh_model<double> sh(epochs.data(), set);
  const dipole::igrf_series<double> series(13, set);
  const dipole::trajectory_series_model<double> built(series);
  const dipole::Vector3<double> v(1200.0, 7300.0, -1800.0);
  for (const double year : {1900.3, 1987.25, 2020.0, 2026.37, 2031.5})
    for (const dipole::Vector3<double>& r :
         {dipole::Vector3<double>(6771e3, 0, 0), dipole::Vector3<double>(1e6, -4e6, 5.2e6),
          dipole::Vector3<double>(0, 0, 6800e3)}) {
      const dipole::field_and_rate<double> a = sh.field_and_rate_E(year, r, v),
                                           b = built.field_and_rate_E(year, r, v);
      // G v: each path's gradient within 64 eps of its scale, sum_n (n + 2)/r S_n <=
      // 15/r sum_n S_n, S_n <= 2 |B| in LEO for IGRF (the dipole dominates), times |v|, plus the
      // time rule's multiply-add on G (4 eps); the SV and its per-second scaling: 2 x 36 eps of
      // the SV's size, below 1e-3 of the first term here.
      const double gv = 64.0 * 15.0 / r.norm() * 2.0 * b.B_E.norm() * v.norm();
      CHECK((a.dB_E_dt_T_s - b.dB_E_dt_T_s).norm() <= 2.0 * (gv + 4.0 * eps * gv) * eps * 1.001);
    }
}

#if defined(DIPOLE_HAS_WMMHR2025)
TEST_CASE("every tool: --model wmmhr is --model-file WMMHR2025.COF byte for byte",
          "[model_file][tools]") {
  const std::string hr = data + "/WMMHR2025.COF";
  const std::string points = "2025.0,6371.2,10,0\n2027.5,6471.2,90,120\n2030,7000,170,240\n";
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{}, {"--sv", "--elements", "--geodetic"}, {"--max-degree", "20"}}) {
    const process_result a =
        run_process(DIPOLE_FIELD_EXE, plus(extra, {"--model", "wmmhr"}), points);
    const process_result b =
        run_process(DIPOLE_FIELD_EXE, plus(extra, {"--model-file", hr}), points);
    REQUIRE(a.status == 0);
    CHECK(a.out == b.out);
  }
  expect_same(DIPOLE_CSV_PATH, {"--samples", "50", "--model", "wmmhr", "--frame", "eci"},
              {"--samples", "50", "--model-file", hr, "--frame", "eci"});
  const std::vector<std::string> track = {
      "--tle",   tle,   "--start", "2026-01-01T00:00:00Z", "--stop", "2026-01-01T00:05:00Z",
      "--frame", "gcrf"};
  expect_same(DIPOLE_TRACK_EXE, plus(track, {"--model", "wmmhr"}),
              plus(track, {"--model-file", hr}));
  expect_same(DIPOLE_CSV_PATH, {"--samples", "5", "--model", "wmmhr", "--rate"},
              {"--samples", "5", "--model-file", hr, "--rate"});
  const std::vector<std::string> compare = {"--compare", "--samples", "40",    "--dt",
                                            "60",        "--epoch",   "2028.1"};
  expect_same(DIPOLE_CSV_PATH, plus(compare, {"--compare-model", "wmmhr"}),
              plus(compare, {"--model-file", hr}));
  expect_refused(DIPOLE_CSV_PATH, "dipole-csv", {"--model", "wmmhr", "--epoch", "2031"},
                 "--epoch 2031: ");
  expect_same(DIPOLE_TRACK_EXE, plus(track, {"--model", "wmmhr", "--rate"}),
              plus(track, {"--model-file", hr, "--rate"}));
  // The gradient at degree 133 is the run-time model's (dipole/sh_model.hpp): the same bytes too.
  const process_result grad_a =
      run_process(DIPOLE_FIELD_EXE, {"--model", "wmmhr", "--gradient"}, points);
  const process_result grad_b =
      run_process(DIPOLE_FIELD_EXE, {"--model-file", hr, "--gradient"}, points);
  INFO(grad_a.err);
  REQUIRE(grad_a.status == 0);
  CHECK(grad_a.out == grad_b.out);
}
#endif

}  // namespace test_model_file_tools
