// dipole-track's attitude (--frame body) and magnetometer columns, tested as a tool: the body
// field on hand cases and its rate against central differences; the sensor columns against the
// model m_S = sat(Q(M C_SB B_B + b + drift + n)) computed here from the tool's own B_B columns;
// the noise's mean and spread against their sampling bounds; reproducibility (threads, runs,
// seeds, a later --start); and each bad input refused with one line and no output file.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "dipole/magnetometer.hpp"
#include "support/catch.hpp"
#include "support/circular_orbit_csv.hpp"
#include "support/csv_table.hpp"
#include "support/numbers.hpp"
#include "support/run_process.hpp"
#include "support/text_file.hpp"

#ifndef DIPOLE_TRACK_EXE
#error "DIPOLE_TRACK_EXE must name the dipole-track binary"
#endif

namespace test_dipole_track_sensor {

namespace {

using dipole::test::circular_orbit_csv;
using dipole::test::round_trip_decimal;
using dipole::test::write_text;

using dipole::test::numbers::eps;
using dipole::test::numbers::pi;

/// A scratch directory with a circular GCRF orbit (a = 6878 km, i = 51.6 deg) sampled every
/// 60 s from 2025-03-01T00:00:00Z for `minutes` minutes, as eph.csv.
struct scratch {
  std::string dir;
  explicit scratch(int minutes = 60) {
    char t[] = "/tmp/dipole_track_sensor_XXXXXX";
    REQUIRE(mkdtemp(t) != nullptr);
    dir = t;
    write_text(eph(), circular_orbit_csv(51.6 * pi / 180, minutes));
  }
  ~scratch() { std::system(("rm -rf '" + dir + "'").c_str()); }
  std::string eph() const { return dir + "/eph.csv"; }
};

dipole::test::process_result track(const scratch& s, std::vector<std::string> args) {
  args.insert(args.begin(), {"--ephemeris", s.eph()});
  return dipole::test::run_process(DIPOLE_TRACK_EXE, args);
}

using dipole::test::parse_csv;
using dipole::test::table;

table run_table(const scratch& s, const std::vector<std::string>& args) {
  const auto r = track(s, args);
  INFO("stderr: " << r.err);
  REQUIRE(r.status == 0);
  REQUIRE(r.err.empty());
  return parse_csv(r.out);
}

const char* const body_cols[3] = {"Bx_B_T", "By_B_T", "Bz_B_T"};
const char* const gcrf_cols[3] = {"Bx_GCRF_T", "By_GCRF_T", "Bz_GCRF_T"};
const char* const sensor_cols[3] = {"mx_S_T", "my_S_T", "mz_S_T"};

/// C of the unit quaternion (w, x, y, z): I + 2 w [v x] + 2 [v x]^2 (the Euler-Rodrigues form).
void dcm_of(const double q[4], double C[3][3]) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  C[0][0] = 1 - 2 * (y * y + z * z), C[0][1] = 2 * (x * y - w * z), C[0][2] = 2 * (x * z + w * y);
  C[1][0] = 2 * (x * y + w * z), C[1][1] = 1 - 2 * (x * x + z * z), C[1][2] = 2 * (y * z - w * x);
  C[2][0] = 2 * (x * z - w * y), C[2][1] = 2 * (y * z + w * x), C[2][2] = 1 - 2 * (x * x + y * y);
}

}  // namespace

TEST_CASE("dipole-track --frame body: hand cases", "[track][sensor]") {
  const scratch s(10);
  const table g = run_table(s, {"--frame", "gcrf", "--rate"});
  SECTION("90 deg about z: v_B = (v_y, -v_x, v_z)") {
    // q = (cos 45, 0, 0, sin 45): C_BN turns a vector by +90 deg about z, (x, y) -> (-y, x)
    // (attitude.hpp: N's x axis has body components (0, 1, 0)).
    const double c = std::sqrt(0.5);
    const table b = run_table(s, {"--frame", "body", "--rate", "--attitude-inertial",
                                  round_trip_decimal(c) + ",0,0," + round_trip_decimal(c)});
    REQUIRE(b.rows.size() == g.rows.size());
    double worst = 0;
    for (std::size_t k = 0; k < g.rows.size(); ++k) {
      const double Bx = g.at(k, "Bx_GCRF_T"), By = g.at(k, "By_GCRF_T"), Bz = g.at(k, "Bz_GCRF_T");
      const double B = g.at(k, "B_T");
      // The quaternion is cos 45 rounded: C's entries are 0 and +-1 within 2 eps, so each
      // component is within 4 eps |B| of the swap.
      const double tol = 4 * eps * B;
      CHECK(std::fabs(b.at(k, "Bx_B_T") + By) <= tol);
      CHECK(std::fabs(b.at(k, "By_B_T") - Bx) <= tol);
      CHECK(std::fabs(b.at(k, "Bz_B_T") - Bz) <= tol);
      worst = std::max(worst, std::fabs(b.at(k, "Bx_B_T") + By) / B);
      // A fixed attitude: the body rate is C_BN dB_N/dt, the rates swapped alike.
      const double dB = std::hypot(g.at(k, "dBx_GCRF_dt_T_s"), g.at(k, "dBy_GCRF_dt_T_s"),
                                   g.at(k, "dBz_GCRF_dt_T_s"));
      CHECK(std::fabs(b.at(k, "dBx_B_dt_T_s") + g.at(k, "dBy_GCRF_dt_T_s")) <= 4 * eps * dB);
      CHECK(std::fabs(b.at(k, "dBy_B_dt_T_s") - g.at(k, "dBx_GCRF_dt_T_s")) <= 4 * eps * dB);
      CHECK(std::fabs(b.at(k, "dBz_B_dt_T_s") - g.at(k, "dBz_GCRF_dt_T_s")) <= 4 * eps * dB);
    }
    std::printf("body 90 deg about z: worst |Bx_B + By_N| / |B| = %.3g\n", worst);
  }
  SECTION("the identity, typed 5e-7 off unit norm, is normalised: the GCRF bytes") {
    const auto b =
        track(s, {"--frame", "body", "--rate", "--attitude-inertial", "1.0000005,0,0,0"});
    REQUIRE(b.status == 0);
    const auto gr = track(s, {"--frame", "gcrf", "--rate"});
    std::string want = gr.out;
    for (const char* c : {"Bx_GCRF_T", "By_GCRF_T", "Bz_GCRF_T"}) {
      const std::string from = c, to = std::string(c).replace(3, 4, "B");
      want.replace(want.find(from), from.size(), to);
      const std::string dfrom = "d" + from.substr(0, from.size() - 2) + "_dt_T_s";
      const std::string dto = "d" + to.substr(0, to.size() - 2) + "_dt_T_s";
      want.replace(want.find(dfrom), dfrom.size(), dto);
    }
    CHECK(b.out == want);
  }
  SECTION("--attitude-orbit: the orbit frame's columns, to the byte") {
    const auto b = track(s, {"--frame", "body", "--rate", "--attitude-orbit"});
    const auto o = track(s, {"--frame", "orbit", "--rate"});
    REQUIRE(b.status == 0);
    const auto body_rows = b.out.substr(b.out.find('\n'));
    CHECK(body_rows == o.out.substr(o.out.find('\n')));
    CHECK(b.out.substr(0, b.out.find('\n')).find("Bx_B_T") != std::string::npos);
  }
  SECTION("a series holding one quaternion: the inertial attitude's bytes") {
    const double q[4] = {0.5, 0.5, -0.5, 0.5};
    const std::string qt = "0.5,0.5,-0.5,0.5";
    write_text(s.dir + "/att.csv", "utc,qw,qx,qy,qz\n2025-03-01T00:00:00Z," + qt +
                                       "\n2025-03-01T00:10:00Z," + qt + "\n");
    const auto a = track(s, {"--frame", "body", "--attitude", s.dir + "/att.csv"});
    const auto i = track(s, {"--frame", "body", "--attitude-inertial", qt});
    REQUIRE(a.status == 0);
    CHECK(a.out == i.out);
    // And C_BN is the rotation of (0.5, 0.5, -0.5, 0.5), computed here.
    double C[3][3];
    dcm_of(q, C);
    const table t = parse_csv(a.out);
    for (std::size_t k = 0; k < t.rows.size(); ++k)
      for (int r = 0; r < 3; ++r) {
        double want = 0;
        for (int j = 0; j < 3; ++j) want += C[r][j] * g.at(k, gcrf_cols[j]);
        // C's entries are 0 and +-1 exactly here; the sums round once or twice: 2 eps |B|.
        CHECK(std::fabs(t.at(k, body_cols[r]) - want) <= 2 * eps * g.at(k, "B_T"));
      }
  }
}

TEST_CASE("dipole-track --frame body --rate: a turning body against central differences",
          "[track][sensor][rate]") {
  const scratch s(30);
  // The body turns at 0.05 rad/s about a fixed axis n: q(t) = (cos(w t / 2), sin(w t / 2) n),
  // sampled every 60 s (1.5 rad per sample, so SLERP's short way is this rotation itself).
  const double w = 0.05, n[3] = {0.48, 0.6, 0.64};
  std::string att = "utc,qw,qx,qy,qz\n";
  for (int k = 0; k <= 30; ++k) {
    const double h = 0.5 * w * 60.0 * k;
    char when[40];
    std::snprintf(when, sizeof when, "2025-03-01T00:%02d:00Z", k);
    att += std::string(when) + "," + round_trip_decimal(std::cos(h));
    for (double c : n) att += "," + round_trip_decimal(std::sin(h) * c);
    att += "\n";
  }
  write_text(s.dir + "/att.csv", att);
  double worst_ratio = 0;
  for (int minute : {3, 11, 20}) {
    // Five samples at t - h, t - h/2, t, t + h/2, t + h, inside one attitude segment.
    const double h = 2.0;
    char start[40], stop[40];
    std::snprintf(start, sizeof start, "2025-03-01T00:%02d:28Z", minute);
    std::snprintf(stop, sizeof stop, "2025-03-01T00:%02d:32Z", minute);
    const table t =
        run_table(s, {"--frame", "body", "--rate", "--attitude", s.dir + "/att.csv", "--start",
                      start, "--stop", stop, "--step", round_trip_decimal(h / 2)});
    REQUIRE(t.rows.size() == 5);
    for (int i = 0; i < 3; ++i) {
      const std::string c = body_cols[i];
      const std::string rate_col = "d" + c.substr(0, c.size() - 2) + "_dt_T_s";
      const double rate = t.at(2, rate_col);
      const double d_h = (t.at(4, c) - t.at(0, c)) / (2 * h);
      const double d_h2 = (t.at(3, c) - t.at(1, c)) / h;
      const double B = t.at(2, "B_T");
      // Richardson: D(h) - rate = c h^2 + ..., D(h) - D(h/2) = (3/4) c h^2, so
      // |D(h) - rate| <= 2 |D(h) - D(h/2)| while the h^4 term is small (w h = 0.1); plus the
      // roundings of the field columns (32 eps |B| each, two differences) and the model's own
      // rate error (the secular variation's hour-long difference: 3e-11 relative, as in
      // test_dipole_track).
      const double rounding = 2 * 32 * eps * B / h;
      const double bound = 2 * std::fabs(d_h - d_h2) + rounding + 5e-17 + 3 * B * 3e-11;
      INFO(c << " rate " << rate << " D(h) " << d_h << " D(h/2) " << d_h2);
      CHECK(std::fabs(rate - d_h) <= bound);
      worst_ratio = std::max(worst_ratio, std::fabs(rate - d_h) / bound);
      // The body's turning dominates: |w x B| ~ 0.05 |B|, against ~1e-3 |B| from the orbit.
      CHECK(std::fabs(rate) < 0.06 * B);
    }
  }
  std::printf("body rate vs central differences: worst |rate - D(h)| / bound %.3g\n", worst_ratio);
}

TEST_CASE("dipole-track: zero noise, the sensor columns are Q(M C_SB B_B + b) exactly",
          "[track][sensor]") {
  const scratch s(60);
  const double lsb = 1e-9;
  const double M[3][3] = {{1.02, 0.003, -0.001}, {-0.002, 0.98, 0.004}, {0.001, 0.002, 1.01}};
  const double mount[4] = {0.6, 0.0, 0.8, 0.0};  // 106 deg about y
  const double b[3] = {2.5e-7, -1.25e-7, 4e-8};
  std::string m_text;
  for (int i = 0; i < 9; ++i) m_text += (i ? "," : "") + round_trip_decimal(M[i / 3][i % 3]);
  const table t = run_table(
      s,
      {"--frame", "body", "--attitude-inertial", "0.5,0.5,0.5,0.5", "--step", "20", "--mag-matrix",
       m_text, "--mag-mount", "0.6,0,0.8,0", "--mag-bias",
       round_trip_decimal(b[0]) + "," + round_trip_decimal(b[1]) + "," + round_trip_decimal(b[2]),
       "--mag-lsb", round_trip_decimal(lsb)});
  double C[3][3];
  dcm_of(mount, C);
  long checked = 0, near_tie = 0;
  for (std::size_t k = 0; k < t.rows.size(); ++k) {
    double B[3], CB[3];
    for (int i = 0; i < 3; ++i) B[i] = t.at(k, body_cols[i]);
    for (int i = 0; i < 3; ++i) CB[i] = C[i][0] * B[0] + C[i][1] * B[1] + C[i][2] * B[2];
    for (int i = 0; i < 3; ++i) {
      const double y = M[i][0] * CB[0] + M[i][1] * CB[1] + M[i][2] * CB[2] + b[i];
      const double got = t.at(k, sensor_cols[i]);
      // Our sum and the tool's fma chain differ by a few eps |B| (~1e-20 T): they can round to
      // different LSBs only within that of a tie (half an LSB), which we count, not check.
      const double frac = y / lsb - std::floor(y / lsb);
      if (std::fabs(frac - 0.5) < 1e-9) {
        ++near_tie;
        continue;
      }
      CHECK(got == std::round(y / lsb) * lsb);
      ++checked;
    }
  }
  CHECK(checked >= 3 * 170);  // 181 samples, three axes
  CHECK(near_tie <= 1);
}

TEST_CASE("dipole-track: white noise and bias, mean and spread within their sampling bounds",
          "[track][sensor][noise]") {
  const scratch s(60);
  const double D = 2e-9, step = 0.25, b[3] = {3e-8, -5e-8, 1e-8};
  const table t = run_table(
      s,
      {"--frame", "body", "--attitude-orbit", "--step", round_trip_decimal(step), "--stop",
       "2025-03-01T00:25:00Z", "--mag-noise", round_trip_decimal(D), "--mag-bias",
       round_trip_decimal(b[0]) + "," + round_trip_decimal(b[1]) + "," + round_trip_decimal(b[2]),
       "--seed", "42"});
  const double sigma = D * std::sqrt(0.5 / step);  // D sqrt(f_s / 2), f_s = 1 / step
  const double N = double(t.rows.size());
  REQUIRE(N == 6001);
  for (int i = 0; i < 3; ++i) {
    double s1 = 0, s2 = 0;
    for (std::size_t k = 0; k < t.rows.size(); ++k) {
      const double n = t.at(k, sensor_cols[i]) - t.at(k, body_cols[i]);  // the field subtracted
      s1 += n;
      s2 += (n - b[i]) * (n - b[i]);
    }
    const double mean = s1 / N, var = s2 / N;
    std::printf("axis %d: mean - b = %.3g sigma/sqrt(N), var / sigma^2 - 1 = %.3g sqrt(2/N)\n", i,
                (mean - b[i]) / (sigma / std::sqrt(N)),
                (var / (sigma * sigma) - 1) / std::sqrt(2 / N));
    // The mean of N normals: within 4 sigma / sqrt(N) of b (a 6e-5 two-sided chance of a
    // false failure); the variance about b: sigma^2 (1 +- 4 sqrt(2 / N)) (chi-squared, N large).
    CHECK(std::fabs(mean - b[i]) <= 4 * sigma / std::sqrt(N));
    CHECK(std::fabs(var / (sigma * sigma) - 1) <= 4 * std::sqrt(2 / N));
  }
}

TEST_CASE("dipole-track: quantised and saturated outputs are whole LSBs, clamped exactly",
          "[track][sensor]") {
  const scratch s(60);
  // 3.5e-5 / 1e-9 = 34999.99999999999 in double: the range keeps its 35000th level.
  const table t = run_table(
      s, {"--frame", "itrf", "--attitude-inertial", "1,0,0,0", "--step", "5", "--mag-noise", "1e-8",
          "--mag-lsb", "1e-9", "--mag-range", "3.5e-5", "--mag-drift", "2e-8,300"});
  const double top = 35000 * 1e-9;
  long clamped = 0;
  for (std::size_t k = 0; k < t.rows.size(); ++k)
    for (int i = 0; i < 3; ++i) {
      const double m = t.at(k, sensor_cols[i]);
      CHECK(m == std::round(m / 1e-9) * 1e-9);  // count * LSB, as the model forms it
      CHECK(std::fabs(m) <= top);
      if (std::fabs(m) == top) ++clamped;
    }
  CHECK(clamped > 20);  // the orbit reaches 51.6 deg: |B| components beyond 35 uT
}

TEST_CASE("dipole-track: the sensor's bytes depend on the seed, not on threads or --start",
          "[track][sensor]") {
  const scratch s(60);
  // 7201 rows at 0.5 s: past one 4096-row drift checkpoint and many formatting blocks (~500
  // rows each), so that the second thread starts mid-run.
  const std::vector<std::string> sensor = {"--frame",
                                           "body",
                                           "--attitude-inertial",
                                           "0.6,0,0,0.8",
                                           "--step",
                                           "0.5",
                                           "--mag-noise",
                                           "3e-9",
                                           "--mag-drift",
                                           "5e-8,120",
                                           "--mag-lsb",
                                           "1e-10",
                                           "--stop",
                                           "2025-03-01T01:00:00Z"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = sensor;
    a.insert(a.end(), extra.begin(), extra.end());
    const auto r = track(s, a);
    REQUIRE(r.status == 0);
    return r.out;
  };
  const std::string one = with({"--threads", "1"});
  const std::string two = with({"--threads", "2"});
  const std::string again = with({"--threads", "2"});
  CHECK(parse_csv(one).rows.size() == 7201);
  CHECK(one == two);
  CHECK(two == again);
  const std::string other = with({"--threads", "1", "--seed", "2"});
  CHECK(other != one);
  const table a = parse_csv(one), o = parse_csv(other);
  long differ = 0;
  for (std::size_t k = 0; k < a.rows.size(); ++k)
    differ += a.rows[k][a.col("mx_S_T")] != o.rows[k][o.col("mx_S_T")];
  CHECK(differ > 7000);  // the noise (0.1 LSB steps) differs almost everywhere
  // A run starting 2044.5 s later (its first row is sample 4089: the drift run from sample 0)
  // gives each instant the bytes of the run from the first epoch.
  const table late = parse_csv(with({"--threads", "2", "--start", "2025-03-01T00:34:04.5Z"}));
  const std::size_t shift = 4089;  // 2044.5 s at 0.5 s
  REQUIRE(late.rows.size() == a.rows.size() - shift);
  long same = 0;
  for (std::size_t k = 0; k < late.rows.size(); ++k) {
    REQUIRE(late.rows[k][0] == a.rows[k + shift][0]);  // the same instant
    for (const char* c : sensor_cols)
      same += late.rows[k][late.col(c)] == a.rows[k + shift][a.col(c)];
  }
  CHECK(same == long(3 * late.rows.size()));
}

// ---- bad input: exit 2, one line naming the flag (or file line), no output file ------------

TEST_CASE("dipole-track: bad attitude and sensor inputs, each refused with one line",
          "[track][sensor][bad]") {
  const scratch s(10);
  const std::string out = s.dir + "/out.csv";
  auto refused = [&](std::vector<std::string> args, const std::vector<std::string>& pieces) {
    args.insert(args.end(), {"-o", out});
    const auto r = track(s, args);
    INFO("args: " <<
         [&] {
           std::string j;
           for (auto& a : args) j += a + " ";
           return j;
         }()
                  << "\nstderr: " << r.err);
    CHECK(r.status == 2);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    for (const auto& p : pieces) CHECK(r.err.find(p) != std::string::npos);
    struct stat st {};
    CHECK(stat(out.c_str(), &st) != 0);
    CHECK(r.out.empty());
  };
  const std::vector<std::string> att = {"--attitude-inertial", "1,0,0,0"};
  auto plus = [](std::vector<std::string> a, std::vector<std::string> b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  write_text(s.dir + "/a.csv",
             "utc,qw,qx,qy,qz\n2025-03-01T00:00:00Z,1,0,0,0\n"
             "2025-03-01T00:05:00Z,1,0,0,0\n");
  write_text(s.dir + "/bad_norm.csv",
             "utc,qw,qx,qy,qz\n2025-03-01T00:00:00Z,1,0,0,0\n"
             "2025-03-01T00:10:00Z,1.5,0,0,0\n");
  write_text(s.dir + "/bad_header.csv", "utc,q0,q1,q2,q3\n2025-03-01T00:00:00Z,1,0,0,0\n");
  write_text(s.dir + "/bad_order.csv",
             "utc,qw,qx,qy,qz\n2025-03-01T00:05:00Z,1,0,0,0\n"
             "2025-03-01T00:01:00Z,1,0,0,0\n");
  refused({"--frame", "body", "--attitude-inertial", "1.5,0,0,0"},
          {"--attitude-inertial", "1.5", "norm 1 within 1e-6"});
  refused({"--frame", "body", "--attitude-inertial", "1,0,0"},
          {"--attitude-inertial", "3 numbers", "four"});
  refused({"--frame", "body", "--attitude-inertial", "nan,0,0,0"}, {"--attitude-inertial", "nan"});
  refused({"--frame", "body", "--attitude", s.dir + "/bad_norm.csv"},
          {"bad_norm.csv:3:", "1.5", "norm 1"});
  refused({"--frame", "body", "--attitude", s.dir + "/bad_header.csv"},
          {"bad_header.csv:1:", "utc,qw,qx,qy,qz"});
  refused({"--frame", "body", "--attitude", s.dir + "/bad_order.csv"},
          {"bad_order.csv:3:", "increase"});
  refused({"--frame", "body", "--attitude", s.dir + "/missing.csv"}, {"missing.csv"});
  refused({"--frame", "body", "--attitude", s.dir + "/a.csv"},
          {"--attitude", "2025-03-01T00:06:00.000000Z", "outside", "00:05:00.000000Z"});
  refused({"--frame", "body"}, {"--frame body", "attitude"});
  refused(plus(att, {"--attitude-orbit"}), {"at most one"});
  refused({"--mag-bias", "0,0,0"}, {"--mag-bias", "attitude"});
  refused(plus(att, {"--mag-noise", "-1e-9", "--step", "1"}), {"--mag-noise", "0 <= X"});
  refused(plus(att, {"--mag-noise", "1e-9"}), {"--mag-noise", "--step"});
  refused(plus(att, {"--mag-drift", "1e-8,100"}), {"--mag-drift", "--step"});
  refused(plus(att, {"--mag-drift", "1e-8,0", "--step", "1"}), {"--mag-drift", "tau > 0"});
  refused(plus(att, {"--mag-drift", "-1e-8,10", "--step", "1"}), {"--mag-drift", "sigma >= 0"});
  refused(plus(att, {"--mag-drift", "1e-8"}), {"--mag-drift", "1 numbers"});
  refused(plus(att, {"--mag-lsb", "0"}), {"--mag-lsb", "0 < X"});
  refused(plus(att, {"--mag-lsb", "-1e-9"}), {"--mag-lsb", "0 < X"});
  refused(plus(att, {"--mag-range", "0"}), {"--mag-range", "0 < X"});
  refused(plus(att, {"--mag-range", "1e-9", "--mag-lsb", "2e-9"}), {"--mag-range", "LSB"});
  refused(plus(att, {"--mag-matrix", "1,0,0,0,1,0,0,0"}), {"--mag-matrix", "8 numbers", "nine"});
  refused(plus(att, {"--mag-matrix", "1,0,0,0,1,0,0,0,x"}), {"--mag-matrix", "'x'"});
  refused(plus(att, {"--mag-bias", "1e-7,2e-7"}), {"--mag-bias", "2 numbers", "three"});
  refused(plus(att, {"--mag-mount", "0.7,0,0,0.7"}), {"--mag-mount", "norm"});
  refused(plus(att, {"--seed", "-1"}), {"--seed"});
}

TEST_CASE("dipole-track: the sensor columns are the library's magnetometer at k = round(t / step)",
          "[track][sensor]") {
  // The wiring, not the model (test_magnetometer checks that): the tool's columns, from the
  // tool's own B_B columns, are magnetometer_run's bytes from sample k0 = round(t0 / step) on,
  // t0 counted from the ephemeris's first epoch: here 00:20:00.5 at 0.5 s, k0 = 2401.
  const scratch s(60);
  const table t = run_table(s, {"--frame",
                                "body",
                                "--attitude-inertial",
                                "0.6,0,0,0.8",
                                "--step",
                                "0.5",
                                "--start",
                                "2025-03-01T00:20:00.5Z",
                                "--stop",
                                "2025-03-01T00:25:00Z",
                                "--mag-noise",
                                "3e-9",
                                "--mag-drift",
                                "5e-8,120",
                                "--mag-bias",
                                "1e-7,0,-2e-7",
                                "--mag-mount",
                                "0.6,0.8,0,0",
                                "--mag-matrix",
                                "1.01,0.002,0,-0.003,0.99,0.001,0,0.004,1",
                                "--mag-lsb",
                                "1e-10",
                                "--mag-range",
                                "4e-5",
                                "--seed",
                                "9"});
  dipole::magnetometer_params<double> p;
  p.matrix << 1.01, 0.002, 0, -0.003, 0.99, 0.001, 0, 0.004, 1.0;
  p.mount_qw = 0.6;
  p.mount_qx = 0.8;
  p.bias_T << 1e-7, 0, -2e-7;
  p.noise_density_T_rtHz = 3e-9;
  p.drift_sigma_T = 5e-8;
  p.drift_tau_s = 120;
  p.sample_rate_Hz = 1 / 0.5;
  p.lsb_T = 1e-10;
  p.range_T = 4e-5;
  p.seed = 9;
  const auto made = dipole::make_magnetometer<double>(p);
  REQUIRE(made.ok());
  dipole::magnetometer_run<double> run(made.value, 2401);
  REQUIRE(t.rows.size() == 600);
  long same = 0;
  for (std::size_t k = 0; k < t.rows.size(); ++k) {
    const dipole::Vector3<double> B(t.at(k, "Bx_B_T"), t.at(k, "By_B_T"), t.at(k, "Bz_B_T"));
    const dipole::Vector3<double> m = run.next(B);
    for (int i = 0; i < 3; ++i) same += t.at(k, sensor_cols[i]) == m[i];
  }
  CHECK(same == 3 * 600);
}

}  // namespace test_dipole_track_sensor
