// The dipole-field app, tested as a tool (docs/style.md, point 13): the official check values through
// the binary, the header, strict parsing with line-numbered messages and exit code 2, write
// errors (/dev/full) with exit code 1, --help, --version and bad options, and -o FILE.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "dipole/igrf.hpp"
#include "dipole/igrf_series.hpp"
#include "dipole/ned.hpp"
#include "dipole/params.hpp"
#include "dipole/version.hpp"
#include "support/catch.hpp"
#include "support/igrf_tolerance.hpp"
#include "support/reference_csv.hpp"
#include "support/text_file.hpp"

#ifndef DIPOLE_FIELD_EXE
#error "DIPOLE_FIELD_EXE must name the dipole-field binary"
#endif

namespace test_dipole_field_app {

using dipole::test::lines_of;

namespace {

struct run_result {
  int status = -1;
  std::string out, err;
};

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string temp_path(const char* tag) {
  std::string t = std::string(P_tmpdir) + "/dipole_field_" + tag + "_XXXXXX";
  const int fd = mkstemp(t.data());
  REQUIRE(fd >= 0);
  close(fd);
  return t;
}

/// Runs dipole-field with `args`, `input` on stdin; stdout goes to `stdout_path` if given (e.g.
/// /dev/full), else it is captured.
run_result run(const std::vector<std::string>& args, const std::string& input,
               const std::string& stdout_path = {}) {
  const std::string in_path = temp_path("in"), out_path = temp_path("out"),
                    err_path = temp_path("err");
  {
    std::ofstream f(in_path, std::ios::binary);
    f << input;
  }
  const std::string target = stdout_path.empty() ? out_path : stdout_path;
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    const int in = open(in_path.c_str(), O_RDONLY);
    const int out = open(target.c_str(), O_WRONLY | O_TRUNC);
    const int err = open(err_path.c_str(), O_WRONLY | O_TRUNC);
    if (in < 0 || out < 0 || err < 0) _exit(126);
    dup2(in, 0);
    dup2(out, 1);
    dup2(err, 2);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(DIPOLE_FIELD_EXE));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(DIPOLE_FIELD_EXE, argv.data());
    _exit(127);
  }
  int wstatus = 0;
  waitpid(pid, &wstatus, 0);
  run_result r;
  r.status = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : 128 + WTERMSIG(wstatus);
  if (stdout_path.empty()) r.out = read_file(out_path);
  r.err = read_file(err_path);
  std::remove(in_path.c_str());
  std::remove(out_path.c_str());
  std::remove(err_path.c_str());
  return r;
}

/// The four numbers of an output line, each parsed in full.
std::vector<double> numbers(const std::string& line) {
  std::vector<double> v;
  for (const std::string& cell : dipole::test::split_csv_line(line)) {
    char* end = nullptr;
    v.push_back(std::strtod(cell.c_str(), &end));
    REQUIRE(*end == '\0');
  }
  REQUIRE(v.size() == 4);
  return v;
}

const char* header = "X_north_nT,Y_east_nT,Z_down_nT,F_nT";

}  // namespace

TEST_CASE("dipole-field reproduces all 400 geocentric check values", "[app][igrf]") {
  const auto rows = dipole::test::read_reference_csv("igrf14_geocentric_visible.csv");
  std::string input;
  for (const auto& row : rows)
    input += row.text("decimal_year") + "," + row.text("radius_km") + "," +
             row.text("colatitude_deg") + "," + row.text("east_longitude_deg") + "\n";
  const run_result r = run({}, input);
  REQUIRE(r.status == 0);
  CHECK(r.err.empty() == false);  // rows after 2030: the extrapolation warning
  CHECK(r.err.find("warning") != std::string::npos);
  const auto lines = lines_of(r.out);
  REQUIRE(lines.size() == rows.size() + 1);
  CHECK(lines[0] == header);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto v = numbers(lines[k + 1]);
    INFO("row " << k + 1 << ": " << lines[k + 1]);
    CHECK(std::abs(v[0] - rows[k].number("X_north_nT")) <= dipole::test::igrf_official_nT);
    CHECK(std::abs(v[1] - rows[k].number("Y_east_nT")) <= dipole::test::igrf_official_nT);
    CHECK(std::abs(v[2] - rows[k].number("Z_down_nT")) <= dipole::test::igrf_official_nT);
    CHECK(std::abs(v[3] - rows[k].number("F_nT")) <= dipole::test::igrf_official_nT);
  }
}

TEST_CASE("dipole-field --geodetic reproduces all 400 geodetic check values, blank-separated",
          "[app][igrf]") {
  const auto rows = dipole::test::read_reference_csv("igrf14_geodetic_visible.csv");
  std::string input;
  for (const auto& row : rows)
    input += row.text("decimal_year") + "  " + row.text("altitude_km") + "\t" +
             row.text("colatitude_deg") + " " + row.text("east_longitude_deg") + "\n";
  const run_result r = run({"--geodetic"}, input);
  REQUIRE(r.status == 0);
  const auto lines = lines_of(r.out);
  REQUIRE(lines.size() == rows.size() + 1);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto v = numbers(lines[k + 1]);
    INFO("row " << k + 1 << ": " << lines[k + 1]);
    CHECK(std::abs(v[0] - rows[k].number("X_north_nT")) <= dipole::test::igrf_official_nT);
    CHECK(std::abs(v[1] - rows[k].number("Y_east_nT")) <= dipole::test::igrf_official_nT);
    CHECK(std::abs(v[2] - rows[k].number("Z_down_nT")) <= dipole::test::igrf_official_nT);
    CHECK(std::abs(v[3] - rows[k].number("F_nT")) <= dipole::test::igrf_official_nT);
  }
}

TEST_CASE("dipole-field prints shortest round-trip numbers equal to the library's", "[app][igrf]") {
  const run_result r = run({}, "2020.5 6871.2 33.3 -71.25\n");
  REQUIRE(r.status == 0);
  const auto v = numbers(lines_of(r.out).at(1));
  // dipole-field's field is the series' at the point's year (igrf_series::field_E), on the
  // position and NED frame it makes from the sines of the colatitude and longitude.
  const auto series = std::make_unique<dipole::igrf_series<double>>(13);  // 250 KB: the heap
  const double colat = dipole::deg_to_rad<double>(33.3L), lon = dipole::deg_to_rad<double>(-71.25L);
  const double st = std::sin(colat), ct = std::cos(colat), sp = std::sin(lon), cp = std::cos(lon);
  const double radius = 6871200.0;
  const Eigen::Vector3d B =
      dipole::dcm_NED_E_from_trig<double>(st, ct, sp, cp) *
      series->field_E(2020.5, Eigen::Vector3d(radius * st * cp, radius * st * sp, radius * ct)) *
      1e9;
  // Same operations on the same doubles, printed with a round-trip format: equal to rounding
  // of the nT scaling (1 ulp) and of the rotation's order of operations (short formula).
  for (int k = 0; k < 3; ++k)
    CHECK(std::abs(v[std::size_t(k)] - B[k]) <= dipole::test::short_formula_rel<double> * B.norm());
}

TEST_CASE("dipole-field --model dipole equals --max-degree 1", "[app][dipole]") {
  const std::string input = "2025.0,7000,10,20\n1950.3,6371.2,0,0\n2033.3,42000,180,-300\n";
  const run_result d = run({"--model", "dipole"}, input);
  const run_result one = run({"--max-degree=1"}, input);
  REQUIRE(d.status == 0);
  REQUIRE(one.status == 0);
  const auto ld = lines_of(d.out), l1 = lines_of(one.out);
  REQUIRE(ld.size() == 4);
  REQUIRE(l1.size() == 4);
  for (std::size_t k = 1; k < 4; ++k) {
    const auto a = numbers(ld[k]), b = numbers(l1[k]);
    for (std::size_t c = 0; c < 4; ++c)
      CHECK(std::abs(a[c] - b[c]) <= dipole::test::short_formula_rel<double> * a[3]);
  }
  // And it is not the full field.
  const auto full = numbers(lines_of(run({}, input).out).at(1));
  CHECK(std::abs(full[2] - numbers(ld[1])[2]) > 100.0);
}

TEST_CASE("dipole-field: bad lines are named on stderr, good lines written, exit 2",
          "[app][errors]") {
  const std::string input =
      "2020,7000,45,10\n"          // 1 good
      "2020,7000,45\n"             // 2 three fields
      "2020,7000,abc,10\n"         // 3 not a number
      "1899.9,7000,45,10\n"        // 4 year out of range
      "2020,7000,180.5,10\n"       // 5 colatitude out of range
      "2020,,45,10\n"              // 6 empty field
      "2020,7000,nan,10\n"         // 7 not finite
      "2020,1e999,45,10\n"         // 8 overflow
      "2020x,7000,45,10\n"         // 9 trailing characters
      "+2020,7000,45,10\n"         // 10 leading '+'
      "2020,100,45,10\n"           // 11 radius below 3485 km
      "\n"                         // 12 blank: skipped
      "# comment\n"                // 13 comment: skipped
      "2020,7000,45,10,5\n"        // 14 five fields
      "2020 , 7000 , 45 , 10\r\n"  // 15 good (blanks around commas, CRLF)
      "2036,7000,45,10";           // 16 year out of range, no final newline
  const run_result r = run({}, input);
  CHECK(r.status == 2);
  const auto out = lines_of(r.out);
  REQUIRE(out.size() == 3);  // header and the two good lines
  CHECK(out[0] == header);
  CHECK(numbers(out[1]) == numbers(out[2]));
  for (int bad : {2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 14, 16}) {
    INFO("line " << bad << "\n" << r.err);
    CHECK(r.err.find("line " + std::to_string(bad) + ":") != std::string::npos);
  }
  for (int good : {1, 12, 13, 15}) {
    INFO("line " << good << "\n" << r.err);
    CHECK(r.err.find("line " + std::to_string(good) + ":") == std::string::npos);
  }
  // The messages say what is allowed.
  CHECK(r.err.find("colatitude_deg") != std::string::npos);
  CHECK(r.err.find("[0, 180]") != std::string::npos);
  CHECK(r.err.find("[1900, 2035]") != std::string::npos);
  CHECK(r.err.find("expected 4") != std::string::npos);
  CHECK(r.err.find("12 bad line(s)") != std::string::npos);
}

TEST_CASE("dipole-field: a write error is reported with exit code 1", "[app][errors]") {
  std::string input;
  for (int k = 0; k < 5000; ++k) input += "2020,7000,45," + std::to_string(k % 360) + "\n";
  const run_result r = run({}, input, "/dev/full");
  CHECK(r.status == 1);
  CHECK(r.err.find("error writing standard output") != std::string::npos);
}

TEST_CASE("dipole-field: --help, --version and bad options", "[app][cli]") {
  const run_result help = run({"--help"}, "");
  CHECK(help.status == 0);
  CHECK(help.out.rfind("Usage: dipole-field [options] < points\n", 0) == 0);
  CHECK(help.out.find("X_north_nT,Y_east_nT,Z_down_nT,F_nT") != std::string::npos);
  const run_result version = run({"--version"}, "");
  CHECK(version.status == 0);
  CHECK(version.out.find(DIPOLE_VERSION_STRING) != std::string::npos);
  CHECK(version.out.find("igrf14") != std::string::npos);
  for (const std::vector<std::string>& args : {std::vector<std::string>{"--frobnicate"},
                                               {"--model", "wmm2025"},
                                               {"--model"},
                                               {"--max-degree", "14"},
                                               {"--max-degree", "0"},
                                               {"--max-degree=x"},
                                               {"--model=dipole", "--max-degree", "3"}}) {
    const run_result r = run(args, "2020,7000,45,10\n");
    INFO(args.at(0));
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    // One line, naming the option and what is allowed.
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(r.err.find(args.at(0).substr(0, args.at(0).find('='))) != std::string::npos);
    CHECK((r.err.find("allowed") != std::string::npos ||
           r.err.find("unknown option") != std::string::npos));
  }
}

TEST_CASE("dipole-field: an overlong line is reported, not held in memory", "[app]") {
  // 1 MB without a newline between two good lines: reported as line 2, the others written.
  const std::string input = "2020,7000,45,10\n" + std::string(1 << 20, '7') + "\n2020,7000,46,10\n";
  const run_result r = run({}, input);
  CHECK(r.status == 2);
  CHECK(r.err.find("line 2: longer than 4096 bytes") != std::string::npos);
  CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 3);  // header and two points
}

TEST_CASE("dipole-field: 20000 random points, poles included, all finite", "[app][full]") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::string input;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double colat = k % 100 == 0 ? 0.0 : k % 100 == 1 ? 180.0 : 180.0 * u(rng);
    char line[128];
    std::snprintf(line, sizeof line, "%.3f,%.3f,%.6f,%.6f\n", 1900.0 + 135.0 * u(rng),
                  6371.2 + 30000.0 * u(rng), colat, -360.0 + 720.0 * u(rng));
    input += line;
  }
  const run_result r = run({}, input);
  REQUIRE(r.status == 0);
  const auto lines = lines_of(r.out);
  REQUIRE(lines.size() == std::size_t(n) + 1);
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const auto v = numbers(lines[k]);
    const bool ok =
        std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]) && v[3] > 10.0 &&
        v[3] < 1e5 &&
        // The printed numbers read back exactly; F and this sum differ only in rounding order.
        std::abs(std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) - v[3]) <=
            4 * std::numeric_limits<double>::epsilon() * v[3];
    if (!ok) FAIL("line " << k << ": " << lines[k]);
  }
}

namespace {
// A fresh empty directory, removed afterwards.
struct scratch_dir {
  std::string path;
  scratch_dir() {
    char tmpl[] = "/tmp/dipole-field-out-XXXXXX";
    path = mkdtemp(tmpl);
  }
  ~scratch_dir() { std::system(("rm -rf '" + path + "'").c_str()); }
  std::string file(const std::string& name) const { return path + "/" + name; }
  std::vector<std::string> entries() const {
    std::vector<std::string> out;
    const std::string list = path + "/.list";
    std::system(("ls -A '" + path + "' > '" + list + "'").c_str());
    for (const auto& e : lines_of(read_file(list)))
      if (e != ".list") out.push_back(e);
    std::remove(list.c_str());
    return out;
  }
};
}  // namespace

TEST_CASE("dipole-field -o FILE: the bytes of standard output, written atomically",
          "[app][output]") {
  std::string input;
  for (int k = 0; k < 3000; ++k)  // 3000 lines: several 64 KB writes
    input += "2020.5," + std::to_string(6400 + k) + ",45," + std::to_string(k % 360) + "\n";
  const run_result to_stdout = run({"--geodetic"}, input);
  REQUIRE(to_stdout.status == 0);
  for (const char* form : {"-o", "--output"}) {
    scratch_dir dir;
    const std::string path = dir.file("field.csv");
    const run_result to_file = run({"--geodetic", form, path}, input);
    INFO(form);
    CHECK(to_file.status == 0);
    CHECK(to_file.out.empty());
    CHECK(to_file.err.empty());
    CHECK(read_file(path) == to_stdout.out);
    CHECK(dir.entries() == std::vector<std::string>{"field.csv"});  // no temporary left
  }
  // "-" is standard output.
  CHECK(run({"--geodetic", "-o", "-"}, input).out == to_stdout.out);
}

TEST_CASE("dipole-field -o FILE: bad input or a bad option leaves no file, an old one untouched",
          "[app][output][errors]") {
  scratch_dir dir;
  const std::string fresh = dir.file("fresh.csv"), old = dir.file("old.csv");
  { std::ofstream(old) << "precious\n"; }
  const std::string input = "2020,7000,45,10\n2020,7000,190,10\n2021,7000,45,10\n";
  for (const std::string& path : {fresh, old}) {
    const run_result bad_line = run({"-o", path}, input);
    CHECK(bad_line.status == 2);
    CHECK(bad_line.err.find("line 2:") != std::string::npos);
    const run_result bad_option = run({"-o", path, "--max-degree", "99"}, input);
    CHECK(bad_option.status == 2);
  }
  CHECK(dir.entries() == std::vector<std::string>{"old.csv"});
  CHECK(read_file(old) == "precious\n");
}

TEST_CASE("dipole-field -o /dev/full and unwritable paths: exit 1 with one line",
          "[app][output][errors]") {
  const run_result full = run({"-o", "/dev/full"}, "2020,7000,45,10\n");
  CHECK(full.status == 1);
  REQUIRE(lines_of(full.err).size() == 1);
  CHECK(full.err.find("dipole-field: error writing /dev/full: No space left on device") !=
        std::string::npos);
  for (const char* path : {"/nonexistent-dir/f.csv", "/proc/dipole-field-test.csv"}) {
    const run_result r = run({"-o", path}, "2020,7000,45,10\n");
    INFO(path);
    CHECK(r.status == 1);
    REQUIRE(lines_of(r.err).size() == 1);
    CHECK(r.err.find(path) != std::string::npos);
  }
}

TEST_CASE("dipole-field -o FILE: SIGTERM or SIGINT while reading leaves nothing behind",
          "[app][output][faults]") {
  for (int sig : {SIGTERM, SIGINT}) {
    scratch_dir dir;
    const std::string path = dir.file("field.csv");
    { std::ofstream(path) << "old\n"; }
    int in[2];
    REQUIRE(pipe(in) == 0);
    const pid_t pid = fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      dup2(in[0], 0);
      close(in[0]);
      close(in[1]);
      execl(DIPOLE_FIELD_EXE, DIPOLE_FIELD_EXE, "-o", path.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    close(in[0]);
    // Some lines, and the input kept open: the app waits for more, with its temporary open.
    const std::string lines = "2020,7000,45,10\n2021,7000,46,11\n";
    REQUIRE(write(in[1], lines.data(), lines.size()) == ssize_t(lines.size()));
    // Wait for the temporary, with no deadline (ctest's timeout is the bound): the app cannot
    // end before we close its input.
    bool temp = false;
    while (!temp) {
      usleep(10000);
      for (const auto& e : dir.entries())
        if (e.rfind("field.csv.tmp.", 0) == 0) temp = true;
    }
    kill(pid, sig);
    int status = 0;
    waitpid(pid, &status, 0);
    close(in[1]);
    CHECK(WIFSIGNALED(status));
    CHECK(WTERMSIG(status) == sig);
    CHECK(dir.entries() == std::vector<std::string>{"field.csv"});
    CHECK(read_file(path) == "old\n");
  }
}

}  // namespace test_dipole_field_app
