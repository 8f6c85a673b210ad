// dipole-csv and dipole-track --model-file: a built-in set's own file (IGRF-14's table, WMM2025's
// .COF) gives the built-in model's output byte for byte (rows, rates, frames, --compare,
// truncation); a file of degree 133 (WMMHR2025) runs through the run-time model, whose
// piecewise-linear time rule along a track (trajectory_sh_model: B(T_k) + (t - T_k) dB/dt) is
// checked against a model folded at the sample's own year; every refusal is exit 2 with one line
// naming the flag.
#include <cmath>
#include <string>
#include <vector>

#include "dipole/io/sh_coefficient_file.hpp"
#include "dipole/sh_model.hpp"
#include "dipole/trajectory_models.hpp"
#include "support/catch.hpp"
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

  expect_refused(DIPOLE_CSV_PATH, "dipole-csv", {"--model-file", hr, "--rate"},
                 "--rate with --model-file of degree 133 and 1 epochs (WMMHR2025): allowed: a "
                 "model file of degree 13 or less with at most 26 epochs");
  expect_refused(DIPOLE_CSV_PATH, "dipole-csv", {"--model-file", hr, "--compare"},
                 "--compare with --model-file of degree 133");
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
  expect_refused(DIPOLE_TRACK_EXE, "dipole-track", plus(track, {"--model-file", hr, "--rate"}),
                 "--rate with --model-file of degree 133 and 1 epochs (WMMHR2025): the rate "
                 "needs the model's gradient");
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
        const double eps = 2.220446049250313e-16;
        const double scale = std::fmax(1.0, set.max_degree / 13.0);
        CHECK((a - b).norm() <= (64.0 * scale + 4.0) * eps * b.norm());
      }
    }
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
  expect_refused(DIPOLE_CSV_PATH, "dipole-csv", {"--model", "wmmhr", "--rate"},
                 "--rate with --model wmmhr of degree 133");
  expect_refused(DIPOLE_CSV_PATH, "dipole-csv", {"--model", "wmmhr", "--epoch", "2031"},
                 "--epoch 2031: ");
  expect_refused(DIPOLE_TRACK_EXE, "dipole-track",
                 {"--tle", tle, "--start", "2026-01-01T00:00:00Z", "--model", "wmmhr", "--rate"},
                 "--rate with --model wmmhr of degree 133");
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
