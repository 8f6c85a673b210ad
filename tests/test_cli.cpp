// dipole-csv tested as a tool: its output, its errors, and the faults it must survive.
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "dipole/dipole.hpp"
#include "dipole/io/csv_cli.hpp"
#include "dipole/io/output_target.hpp"
#include "support/catch.hpp"
#include "support/reference_csv.hpp"
#include "support/run_process.hpp"
#include "support/text_file.hpp"
#include "support/tolerance.hpp"

#ifndef DIPOLE_CSV_PATH
#error "DIPOLE_CSV_PATH must name the dipole-csv binary"
#endif

namespace test_cli {

using dipole::test::lines_of;
using dipole::test::process_result;
using dipole::test::run_process;
using dipole::test::slurp;

namespace {
const std::string csv_app = DIPOLE_CSV_PATH;

// A fresh empty directory per test, removed afterwards.
struct temp_dir {
  std::string path;
  temp_dir() {
    char tmpl[] = "/tmp/dipole-cli-XXXXXX";
    path = mkdtemp(tmpl);
  }
  ~temp_dir() { std::system(("rm -rf '" + path + "'").c_str()); }
  std::string file(const std::string& name) const { return path + "/" + name; }
  // Every entry of the directory, to prove nothing (not even a temporary) was left.
  std::vector<std::string> entries() const {
    const process_result r = run_process("/bin/ls", {"-A", path});
    std::vector<std::string> out;
    std::istringstream in(r.out);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
  }
};

}  // namespace

TEST_CASE("the default run writes the report's 54000 rows under the exact header", "[cli]") {
  const process_result r = run_process(csv_app, {});
  REQUIRE(r.status == 0);
  CHECK(r.err.empty());
  const auto lines = lines_of(r.out);
  REQUIRE(lines.size() == 54001);
  CHECK(lines[0] == "t_s,Hx_T,Hy_T,Hz_T,Hx0,Hy0,Hz0");
  CHECK(r.out.back() == '\n');
  // Every row is finite and unit norm to within 2 eps after the shortest-form round trip,
  // which is exact, so the library's own 2 eps bound (tolerance.hpp) applies.
  const dipole::orbit_field_model<double> model(dipole::report_case<double>());
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const auto cells = dipole::test::split_csv_line(lines[k]);
    REQUIRE(cells.size() == 7);
    double v[7];
    for (int c = 0; c < 7; ++c) v[c] = std::strtod(cells[std::size_t(c)].c_str(), nullptr);
    const double t = double(k - 1) * 0.1;
    REQUIRE(v[0] == t);  // t from k, not accumulated
    const auto x = (long double)v[4], y = (long double)v[5], z = (long double)v[6];
    const long double n = std::sqrt(x * x + y * y + z * z);
    REQUIRE(std::abs(n - 1.0L) <= 2.0L * (long double)std::numeric_limits<double>::epsilon());
    if (k % 4999 == 1) {  // a row equals the library's value, bit for bit
      const Eigen::Vector3d H = model.field_O(t);
      const Eigen::Vector3d u = dipole::unit_vector(H);
      CHECK(v[1] == H[0]);
      CHECK(v[2] == H[1]);
      CHECK(v[3] == H[2]);
      CHECK(v[4] == u[0]);
      CHECK(v[5] == u[1]);
      CHECK(v[6] == u[2]);
    }
  }
}

TEST_CASE("a file gets the same bytes as standard output, and flags override --n", "[cli]") {
  temp_dir dir;
  const process_result a = run_process(csv_app, {"--samples", "100", "-o", dir.file("a.csv")});
  const process_result b = run_process(csv_app, {"--samples=100"});
  REQUIRE(a.status == 0);
  REQUIRE(b.status == 0);
  CHECK(a.out.empty());
  CHECK(slurp(dir.file("a.csv")) == b.out);
  CHECK(dir.entries() == std::vector<std::string>{"a.csv"});
  const process_result synced =
      run_process(csv_app, {"--samples", "100", "--sync", "-o", dir.file("a.csv")});
  CHECK(synced.status == 0);
  CHECK(slurp(dir.file("a.csv")) == b.out);

  // --n 40 with --inclination-deg 90 and --r0-km 6918.14 is the n = 20 case again.
  const process_result c = run_process(
      csv_app, {"--n", "40", "--inclination-deg", "90", "--r0-km", "6918.14", "--samples", "100"});
  REQUIRE(c.status == 0);
  CHECK(c.out == b.out);
  const process_result d = run_process(csv_app, {"--altitude-km", "540", "--samples", "100"});
  CHECK(d.out == b.out);
  const process_result e = run_process(csv_app, {"--n", "0", "--samples", "100"});
  CHECK(e.out != b.out);
}

TEST_CASE("parallel formatting (--threads) and writes the same bytes", "[cli]") {
  // 100003 rows: many blocks of rows (row_stream.hpp: ~1500 CSV rows each) and a short last one.
  const process_result one = run_process(csv_app, {"--samples", "100003", "--threads", "1"});
  REQUIRE(one.status == 0);
  for (const char* n : {"2", "3", "7"}) {
    const process_result many = run_process(csv_app, {"--samples", "100003", "--threads", n});
    CHECK(many.status == 0);
    CHECK(many.err.empty());
    CHECK(many.out == one.out);
  }
  const process_result full = run_process(csv_app, {"--threads", "2", "-o", "/dev/full"});
  CHECK(full.status == 1);
  CHECK(lines_of(full.err).size() == 1);
}

TEST_CASE("npy output: one size, the same bytes for any thread count, faults", "[cli][npy]") {
  // 20011 rows: several blocks; each record is 7 float64 fields after a 64-byte-aligned header.
  const process_result one =
      run_process(csv_app, {"--samples", "20011", "--format", "npy", "--threads", "1"});
  REQUIRE(one.status == 0);
  CHECK(one.err.empty());
  REQUIRE(one.out.size() > 10);
  CHECK(one.out.compare(0, 6, "\x93NUMPY") == 0);
  const std::size_t header =
      10 + (std::size_t(std::uint8_t(one.out[8])) | std::size_t(std::uint8_t(one.out[9])) << 8);
  CHECK(header % 64 == 0);
  CHECK(one.out.size() == header + 20011 * 7 * 8);
  for (const char* n : {"2", "3", "7"}) {
    const process_result many =
        run_process(csv_app, {"--samples", "20011", "--format", "npy", "--threads", n});
    CHECK(many.status == 0);
    CHECK(many.out == one.out);
  }
  temp_dir dir;
  const std::string path = dir.file("f.npy");
  const process_result file =
      run_process(csv_app, {"--samples", "20011", "--format", "npy", "--threads", "2", "-o", path});
  CHECK(file.status == 0);
  CHECK(slurp(path) == one.out);
  for (const char* threads : {"1", "2"}) {
    const process_result full =
        run_process(csv_app, {"--format", "npy", "--threads", threads, "-o", "/dev/full"});
    CHECK(full.status == 1);
    CHECK(full.err.find("No space left on device") != std::string::npos);
    CHECK(lines_of(full.err).size() == 1);
  }
  const process_result closed = run_process(csv_app, {"--format", "npy"}, {}, {}, 100);
  CHECK(closed.status == 128 + SIGPIPE);
  CHECK(closed.err.empty());
}

TEST_CASE("sharded runs (--first-index, --no-header) concatenate to the single run", "[cli]") {
  // Three uneven shards of 1000 rows, each formatted with its own thread count, at a time grid
  // whose t0 + k dt rounds differently from an accumulated sum.
  const std::vector<std::string> grid = {"--t0", "-3.3", "--dt", "0.7"};
  const std::int64_t shard_rows[3] = {137, 600, 263};
  for (const std::vector<std::string>& model :
       {std::vector<std::string>{}, std::vector<std::string>{"--model", "igrf", "--rate"}}) {
    auto args = [&](std::int64_t first, std::int64_t rows, std::vector<std::string> more) {
      std::vector<std::string> a = grid;
      a.insert(a.end(), model.begin(), model.end());
      a.insert(a.end(), {"--samples", std::to_string(rows)});
      if (first >= 0) a.insert(a.end(), {"--first-index", std::to_string(first)});
      a.insert(a.end(), more.begin(), more.end());
      return a;
    };
    const process_result single = run_process(csv_app, args(-1, 1000, {}));
    REQUIRE(single.status == 0);
    std::string joined;
    std::int64_t first = 0;
    for (int s = 0; s < 3; ++s) {
      std::vector<std::string> more = {"--threads", std::to_string(s + 1)};
      if (s > 0) more.push_back("--no-header");
      const process_result shard = run_process(csv_app, args(first, shard_rows[s], more));
      REQUIRE(shard.status == 0);
      CHECK(shard.err.empty());
      joined += shard.out;
      first += shard_rows[s];
    }
    CHECK(joined == single.out);
    // --first-index 0 is the default; --no-header drops exactly the first line.
    const process_result zero = run_process(csv_app, args(0, 1000, {}));
    CHECK(zero.out == single.out);
    const process_result bare = run_process(csv_app, args(-1, 1000, {"--no-header"}));
    CHECK(bare.out == single.out.substr(single.out.find('\n') + 1));

    // npy: each shard is a complete file (its own header); the records are the single run's.
    const process_result single_npy = run_process(csv_app, args(-1, 1000, {"--format", "npy"}));
    REQUIRE(single_npy.status == 0);
    // One float64 field per CSV column.
    const std::string header = lines_of(single.out)[0];
    const std::size_t row_bytes =
        8 * std::size_t(std::count(header.begin(), header.end(), ',') + 1);
    REQUIRE(single_npy.out.size() > 1000 * row_bytes);
    const std::string records = single_npy.out.substr(single_npy.out.size() - 1000 * row_bytes);
    std::string joined_records;
    first = 0;
    for (int s = 0; s < 3; ++s) {
      const process_result shard =
          run_process(csv_app, args(first, shard_rows[s], {"--format", "npy"}));
      REQUIRE(shard.status == 0);
      const std::size_t bytes = std::size_t(shard_rows[s]) * row_bytes;
      REQUIRE(shard.out.size() > bytes);
      CHECK(shard.out.compare(0, 6, "\x93NUMPY") == 0);
      joined_records += shard.out.substr(shard.out.size() - bytes);
      first += shard_rows[s];
    }
    CHECK(joined_records == records);
  }
}

TEST_CASE("the known values come out of the app", "[cli]") {
  // The reference rows of n = 0 and n = 40 at t = 0, through the command line.
  for (const auto& row : dipole::test::read_reference_csv("seed_visible.csv")) {
    if (row.number("t_s") != 0) continue;
    const int n = row.text("case") == "n0_t0" ? 0 : row.text("case") == "n40_t0" ? 40 : 20;
    const process_result r = run_process(csv_app, {"--n", std::to_string(n), "--samples", "1"});
    REQUIRE(r.status == 0);
    const auto cells = dipole::test::split_csv_line(lines_of(r.out).at(1));
    const double K = row.number("K");
    // docs/errata.md bound at t = 0: 1e-14 K per vector, so per component too.
    CHECK(std::abs(std::strtod(cells[1].c_str(), nullptr) - row.number("H1")) <= 1e-14 * K);
    CHECK(std::abs(std::strtod(cells[2].c_str(), nullptr) - row.number("H2")) <= 1e-14 * K);
    CHECK(std::strtod(cells[3].c_str(), nullptr) == 0.0);
  }
}

TEST_CASE("bad command lines: exit 2, one line naming the flag, no output file", "[cli]") {
  struct bad {
    std::vector<std::string> args;
    std::string must_mention;
  };
  const std::vector<bad> cases = {
      {{"--dt", "abc"}, "--dt"},
      {{"--dt", "0"}, "--dt"},
      {{"--dt", "-0.1"}, "--dt"},
      {{"--dt", "1e7"}, "--dt"},
      {{"--dt", "nan"}, "--dt"},
      {{"--dt", "inf"}, "--dt"},
      {{"--dt", "0.1s"}, "--dt"},
      {{"--dt", " 0.1"}, "--dt"},
      {{"--dt", "+0.1"}, "--dt"},
      {{"--dt", ""}, "--dt"},
      {{"--dt", "1e999"}, "--dt"},
      {{"--dt"}, "--dt"},
      {{"--samples", "0"}, "--samples"},
      {{"--format", "NPY"}, "--format"},
      {{"--format", "parquet"}, "--format"},
      {{"--format"}, "--format"},
      {{"--compare", "--format", "npy"}, "--format"},
      {{"--samples", "-5"}, "--samples"},
      {{"--samples", "1.5"}, "--samples"},
      {{"--samples", "1e3"}, "--samples"},
      {{"--samples", "99999999999999999999"}, "--samples"},
      {{"--samples", "20000000000"}, "--samples"},
      {{"--samples"}, "--samples"},
      {{"--n", "-1"}, "--n"},
      {{"--n", "201"}, "--n"},
      {{"--n", "twenty"}, "--n"},
      {{"--r0-km", "6378.14"}, "--r0-km"},
      {{"--r0-km", "6000"}, "--r0-km"},
      {{"--r0-km", "-7000"}, "--r0-km"},
      {{"--altitude-km", "0"}, "--altitude-km"},
      {{"--altitude-km", "-100"}, "--altitude-km"},
      {{"--r0-km", "7000", "--altitude-km", "500"}, "--altitude-km"},
      {{"--inclination-deg", "181"}, "--inclination-deg"},
      {{"--inclination-deg", "-1"}, "--inclination-deg"},
      {{"--tilt-deg", "200"}, "--tilt-deg"},
      {{"--moment", "0"}, "--moment"},
      {{"--moment", "-7.9e15"}, "--moment"},
      {{"--moment", "1e-300"}, "--moment"},
      {{"--dt", "1e-320"}, "--dt"},
      {{"--mu", "0"}, "--mu"},
      {{"--mu", "x"}, "--mu"},
      {{"--earth-rate", "2"}, "--earth-rate"},
      {{"--earth-rate", "NaN"}, "--earth-rate"},
      {{"--t0", "2e9"}, "--t0"},
      {{"--t0", "9e8", "--samples", "2000000000", "--dt", "1"}, "--t0"},
      {{"--foo"}, "--foo"},
      {{"--Dt", "0.1"}, "--Dt"},
      {{"positional"}, "positional"},
      {{"--dt", "0.1", "--dt", "0.2"}, "--dt"},
      {{"--n=5", "--n", "6"}, "--n"},
      {{"-o"}, "--output"},
      {{"--output="}, "--output"},
      {{"-x"}, "-x"},
      // Regression (found in review): a flag without its value once took the next flag.
      {{"--dt", "--rate"}, "--dt needs a value"},
      {{"--samples", "--dt", "1"}, "--samples needs a value"},
      {{"--threads", "0"}, "--threads"},
      {{"--frame", "body"}, "--frame"},
      {{"--frame"}, "--frame"},
      {{"--rate=yes"}, "--rate"},
      {{"--sync=1"}, "--sync"},
      {{"--model", "wmm2025"}, "--model"},
      {{"--epoch", "1899.9"}, "--epoch"},
      {{"--epoch", "2035.1"}, "--epoch"},
      {{"--epoch", "year"}, "--epoch"},
      {{"--model", "igrf", "--max-degree", "0"}, "--max-degree"},
      {{"--model", "igrf", "--max-degree", "14"}, "--max-degree"},
      {{"--max-degree", "5"}, "--max-degree"},
      {{"--compare", "--rate"}, "--compare"},
      {{"--compare", "--model", "igrf"}, "--compare"},
      {{"--compare-series", "x.csv"}, "--compare-series"},
      {{"--rate", "--rate"}, "--rate"},
      {{"--raan-deg", "400"}, "--raan-deg"},
      {{"--arg-lat-deg", "x"}, "--arg-lat-deg"},
      {{"--gmst-deg", "-361"}, "--gmst-deg"},
      {{"--pole-lon-deg", "inf"}, "--pole-lon-deg"},
      {{"--threads", "65"}, "--threads"},
      {{"--first-index", "-1"}, "--first-index"},
      {{"--first-index", "1.5"}, "--first-index"},
      {{"--first-index", "1000000000001"}, "--first-index"},
      // Within its own range, but the last row's time is not: t0 + (K+N-1) dt > 1e9 s.
      {{"--first-index", "1000000000000", "--dt", "1"}, "--first-index"},
      {{"--no-header", "--format", "npy"}, "--no-header"},
      {{"--compare", "--first-index", "5"}, "--first-index"},
      {{"--compare", "--no-header"}, "--no-header"},
      // Regression (found by fuzz_csv_args): a control character in a word once split the
      // message over two lines; it is now shown escaped.
      {{"--dt", "0.1\n2"}, "0.1\\x0a2"},
      {{"--fo\no"}, "--fo\\x0ao"},
  };
  REQUIRE(cases.size() >= 40);
  for (const bad& c : cases) {
    temp_dir dir;
    std::vector<std::string> args = c.args;
    const bool has_output = std::find(args.begin(), args.end(), "-o") != args.end() ||
                            std::find(args.begin(), args.end(), "--output=") != args.end();
    if (!has_output)  // in front, so that a flag at the end really lacks its value
      args.insert(args.begin(), {"-o", dir.file("out.csv")});
    std::string shown;
    for (const auto& a : c.args) shown += " '" + a + "'";
    INFO("dipole-csv" << shown);
    const process_result r = run_process(csv_app, args, {}, dir.path);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    const auto err_lines = lines_of(r.err);
    REQUIRE(err_lines.size() == 1);
    CHECK(err_lines[0].rfind("dipole-csv: ", 0) == 0);
    CHECK(err_lines[0].find(c.must_mention) != std::string::npos);
    // A bad value states what is allowed; an unknown word points to --help.
    const bool states_allowed = err_lines[0].find("; allowed: ") != std::string::npos ||
                                err_lines[0].find("; see --help") != std::string::npos;
    CHECK(states_allowed);
    CHECK(dir.entries().empty());
  }
}

TEST_CASE("help and version", "[cli]") {
  const process_result h = run_process(csv_app, {"--help"});
  CHECK(h.status == 0);
  CHECK(h.err.empty());
  for (const char* flag :
       {"--n", "--inclination-deg", "--r0-km", "--altitude-km", "--tilt-deg", "--moment", "--mu",
        "--earth-rate", "--dt", "--samples", "--t0", "--output", "Examples", "Exit status"})
    CHECK(h.out.find(flag) != std::string::npos);
  const process_result v = run_process(csv_app, {"--version"});
  CHECK(v.status == 0);
  CHECK(v.out == std::string("dipole-csv ") + dipole::version_string + "\n");
}

TEST_CASE("output faults are detected and leave no partial file", "[cli][faults]") {
  SECTION("a full disk: message, exit 1") {
    const process_result r = run_process(csv_app, {"-o", "/dev/full"});
    CHECK(r.status == 1);
    CHECK(r.err.find("No space left on device") != std::string::npos);
    CHECK(lines_of(r.err).size() == 1);
  }
  SECTION("a directory that does not exist, and one that cannot be written") {
    for (const char* path : {"/nonexistent-dir/f.csv", "/proc/dipole-test.csv"}) {
      const process_result r = run_process(csv_app, {"-o", path});
      CHECK(r.status == 1);
      CHECK(r.err.find(path) != std::string::npos);
      CHECK(lines_of(r.err).size() == 1);
    }
  }
  SECTION("the output is a directory") {
    temp_dir dir;
    const process_result r = run_process(csv_app, {"-o", dir.path});
    CHECK(r.status == 1);
    CHECK(r.err.find("is a directory") != std::string::npos);
  }
  SECTION("a closed pipe ends quietly with status 141") {
    const process_result r = run_process(csv_app, {}, {}, {}, 100);
    CHECK(r.status == 128 + SIGPIPE);
    CHECK(r.err.empty());
  }
  SECTION("an error keeps an existing file untouched") {
    temp_dir dir;
    const std::string path = dir.file("keep.csv");
    { std::ofstream(path) << "precious\n"; }
    const process_result r = run_process(csv_app, {"--dt", "0", "-o", path});
    CHECK(r.status == 2);
    CHECK(slurp(path) == "precious\n");
  }
  SECTION("a signal while --compare writes its second file removes the first's temporary") {
    // No clock: the series goes to a FIFO, so the writer blocks in it until we read, and the
    // signal lands while the table's temporary exists, however slow the build.
    temp_dir dir;
    const std::string table = dir.file("table.md"), series = dir.file("series.csv");
    REQUIRE(mkfifo(series.c_str(), 0600) == 0);
    const pid_t pid = fork();
    if (pid == 0) {
      // 20000 rows of ~96 bytes: 1.9 MB, more than a pipe holds (at most 1 MiB, pipe-max-size).
      execl(csv_app.c_str(), csv_app.c_str(), "--compare", "-o", table.c_str(), "--compare-series",
            series.c_str(), "--samples", "20000", "--dt", "1", static_cast<char*>(nullptr));
      _exit(127);
    }
    // Opening the read end waits for the writer to open the FIFO, i.e. for the table to be in
    // its temporary; one byte read means the series is being written.
    const int fifo = open(series.c_str(), O_RDONLY);
    REQUIRE(fifo >= 0);
    char byte = 0;
    CHECK(read(fifo, &byte, 1) == 1);
    bool table_temp = false;
    for (const auto& e : dir.entries())
      if (e.rfind("table.md.tmp.", 0) == 0) table_temp = true;
    CHECK(table_temp);
    kill(pid, SIGINT);
    int status = 0;
    waitpid(pid, &status, 0);
    close(fifo);  // only now: a reader gone earlier would end the writer by EPIPE instead
    CHECK(WIFSIGNALED(status));
    CHECK(dir.entries() == std::vector<std::string>{"series.csv"});  // the FIFO alone
  }
  SECTION("a signal with two temporaries open removes both") {
    // Regression (found in review): a second output once overwrote the first one's entry for
    // the signal handler, which then left the first temporary behind. Two outputs in a child
    // that says when both are open, then waits for the signal.
    temp_dir dir;
    int ready[2], hold[2];
    REQUIRE(pipe(ready) == 0);
    REQUIRE(pipe(hold) == 0);
    const pid_t pid = fork();
    if (pid == 0) {
      close(ready[0]);
      close(hold[1]);
      dipole::io::output_target a, b;
      std::string error;
      if (!a.open(dir.file("a.csv"), error) || !b.open(dir.file("b.csv"), error)) _exit(3);
      if (write(ready[1], "x", 1) != 1) _exit(4);
      char c = 0;
      while (read(hold[0], &c, 1) != 0) {
      }  // until the signal (or the parent's end closing)
      _exit(5);
    }
    close(ready[1]);
    close(hold[0]);
    char c = 0;
    REQUIRE(read(ready[0], &c, 1) == 1);
    CHECK(dir.entries().size() == 2);  // both temporaries exist
    kill(pid, SIGINT);
    int status = 0;
    waitpid(pid, &status, 0);
    close(ready[0]);
    close(hold[1]);
    CHECK(WIFSIGNALED(status));
    CHECK(dir.entries().empty());
  }
  SECTION("SIGTERM and SIGINT during a long write leave nothing behind") {
    for (int sig : {SIGTERM, SIGINT}) {
      temp_dir dir;
      const std::string path = dir.file("long.csv");
      { std::ofstream(path) << "old\n"; }
      const pid_t pid = fork();
      if (pid == 0) {
        execl(csv_app.c_str(), csv_app.c_str(), "--samples", "1000000000", "-o", path.c_str(),
              static_cast<char*>(nullptr));
        _exit(127);
      }
      // Wait for the temporary to exist, with no deadline (ctest's timeout is the bound): the
      // run writes 1e9 rows, so it is still writing when the signal lands, however fast.
      bool writing = false, exited = false;
      while (!writing && !exited) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        for (const auto& e : dir.entries())
          if (e.rfind("long.csv.tmp.", 0) == 0) writing = true;
        siginfo_t info{};  // has the child ended (left for waitpid below)?
        exited =
            waitid(P_PID, id_t(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid != 0;
      }
      CHECK(writing);
      kill(pid, sig);
      int status = 0;
      waitpid(pid, &status, 0);
      CHECK(WIFSIGNALED(status));
      CHECK(WTERMSIG(status) == sig);
      CHECK(dir.entries() == std::vector<std::string>{"long.csv"});
      CHECK(slurp(path) == "old\n");
    }
  }
}

namespace {
std::vector<std::vector<double>> rows_of(const std::string& csv) {
  std::vector<std::vector<double>> rows;
  const auto lines = lines_of(csv);
  for (std::size_t k = 1; k < lines.size(); ++k) {
    std::vector<double> row;
    for (const auto& cell : dipole::test::split_csv_line(lines[k]))
      row.push_back(std::strtod(cell.c_str(), nullptr));
    rows.push_back(row);
  }
  return rows;
}
std::string sha256_of(const std::string& bytes) {
  const process_result r = run_process("/usr/bin/sha256sum", {"-"}, bytes);
  return r.out.substr(0, 64);
}
}  // namespace

TEST_CASE("the default run is byte-identical to the first dipole-csv", "[cli]") {
  std::ifstream golden(std::string(DIPOLE_TEST_DATA_DIR) + "/dipole_csv_default.sha256");
  std::string expected;
  golden >> expected;
  REQUIRE(expected.size() == 64);
  CHECK(sha256_of(run_process(csv_app, {}).out) == expected);
  // The new flags at their defaults change nothing either.
  const process_result explicit_defaults =
      run_process(csv_app, {"--raan-deg", "0", "--arg-lat-deg", "0", "--gmst-deg", "0",
                            "--pole-lon-deg", "-90", "--frame", "orbit"});
  CHECK(sha256_of(explicit_defaults.out) == expected);
}

TEST_CASE("frames: the headers name them and ECI/ECEF equal the vector dipole", "[cli][frames]") {
  const std::vector<std::string> geometry = {
      "--raan-deg",     "33",     "--arg-lat-deg",     "-71",  "--gmst-deg", "150",
      "--pole-lon-deg", "-72.76", "--inclination-deg", "51.6", "--samples",  "600",
      "--dt",           "10"};
  dipole::io::csv_request request;
  {
    std::vector<const char*> argv = {"dipole-csv"};
    for (const auto& g : geometry) argv.push_back(g.c_str());
    REQUIRE(dipole::io::parse_csv_args(int(argv.size()), argv.data(), request).status ==
            dipole::io::parse_status::run);
  }
  const dipole::orbit_params<double> p = dipole::io::orbit_params_of(request);
  const auto dip = dipole::vector_dipole<double>::from_params(p);
  const double K = p.field_scale_T();

  for (const std::string frame : {"eci", "ecef"}) {
    std::vector<std::string> args = geometry;
    args.insert(args.end(), {"--frame", frame});
    const process_result r = run_process(csv_app, args);
    REQUIRE(r.status == 0);
    const std::string tag = frame == "eci" ? "_ECI" : "_ECEF";
    CHECK(lines_of(r.out)[0] == "t_s,Hx" + tag + "_T,Hy" + tag + "_T,Hz" + tag + "_T,Hx0" + tag +
                                    ",Hy0" + tag + ",Hz0" + tag);
    for (const auto& row : rows_of(r.out)) {
      const double t = row[0];
      const auto s = dipole::circular_state_N(p, t);
      const double theta = dipole::earth_rotation_angle_rad(p, t);
      const Eigen::Vector3d B =
          frame == "eci" ? dip.field_N(s.r_N, theta) : dip.field_E(dipole::dcm_EN(theta) * s.r_N);
      // Closed form rotated against the vector dipole: 64 eps K (tolerance.hpp), plus the
      // rotation's 3 roundings of components <= 2K.
      CHECK((Eigen::Vector3d(row[1], row[2], row[3]) - B).norm() <=
            dipole::test::vector_vs_closed_form_over_K<double> * K +
                6 * std::numeric_limits<double>::epsilon() * K);
    }
  }
}

TEST_CASE("rate columns are the time derivative of the field columns", "[cli][rates]") {
  const std::vector<std::string> base = {"--raan-deg", "20", "--arg-lat-deg", "10",
                                         "--gmst-deg", "75", "--samples",     "2000",
                                         "--dt",       "1",  "--rate"};
  const double w0 = dipole::report_case<double>().mean_motion_rad_s();
  const double we = double(dipole::constants::report_earth_rate_rad_s);
  const double K = dipole::report_case<double>().field_scale_T();
  for (const std::string frame : {"orbit", "eci", "ecef"}) {
    std::vector<std::string> args = base;
    args.insert(args.end(), {"--frame", frame});
    const process_result r = run_process(csv_app, args);
    REQUIRE(r.status == 0);
    const auto header = dipole::test::split_csv_line(lines_of(r.out)[0]);
    REQUIRE(header.size() == 10);
    CHECK(header[7].rfind("dHx", 0) == 0);
    CHECK(header[9].find("_dt_T_s") != std::string::npos);
    const auto rows = rows_of(r.out);
    // Central difference with h = 1 s: truncation h^2/6 |B'''|. The field's components are
    // sums of harmonics of frequency <= 2 w0 + |we| and amplitude <= 2K, three of them at most,
    // so |B'''| <= 6K (2 w0 + |we|)^3; the values' own rounding (64 eps K) over 2h is 1e-19.
    const double W = 2 * w0 + we;
    const double bound = 6 * K * W * W * W / 6 + 1e-18;
    double worst = 0;
    for (std::size_t k = 1; k + 1 < rows.size(); ++k)
      for (std::size_t c = 0; c < 3; ++c) {
        const double fd = (rows[k + 1][1 + c] - rows[k - 1][1 + c]) / 2;
        worst = std::max(worst, std::abs(fd - rows[k][7 + c]));
      }
    INFO(frame << ": worst |finite difference - rate| = " << worst << " T/s, bound " << bound);
    CHECK(worst <= bound);
    // Not vacuous: the rates are many orders of magnitude above the bound.
    CHECK(std::abs(rows[500][7]) + std::abs(rows[500][9]) > 1e4 * bound);
  }
}

TEST_CASE("IGRF along the orbit: degree 1 is the epoch dipole, in every frame", "[cli][igrf]") {
  // IGRF-14 truncated at degree 1 is exactly the centred dipole of the epoch (docs/igrf-notes.md),
  // which --epoch feeds to the closed form: the two paths share no code past the coefficients.
  const std::vector<std::string> base = {
      "--epoch",    "2017.3", "--inclination-deg", "63",  "--raan-deg", "40",
      "--gmst-deg", "-20",    "--samples",         "700", "--dt",       "8",
      "--rate"};
  for (const std::string frame : {"orbit", "eci", "ecef"}) {
    std::vector<std::string> a = base, b = base;
    a.insert(a.end(), {"--frame", frame});
    b.insert(b.end(), {"--frame", frame, "--model", "igrf", "--max-degree", "1"});
    const process_result closed = run_process(csv_app, a);
    const process_result igrf = run_process(csv_app, b);
    REQUIRE(closed.status == 0);
    REQUIRE(igrf.status == 0);
    CHECK(lines_of(closed.out)[0] == lines_of(igrf.out)[0]);
    const auto ra = rows_of(closed.out), rb = rows_of(igrf.out);
    REQUIRE(ra.size() == rb.size());
    const double K = std::abs(ra[0][1]) + std::abs(ra[0][2]) + std::abs(ra[0][3]);  // ~ |B|
    const double w = 1.2e-3;  // w0 + we for this orbit, rounded up [rad/s]
    double worst_field = 0, worst_rate = 0;
    for (std::size_t k = 0; k < ra.size(); ++k) {
      CHECK(ra[k][0] == rb[k][0]);
      for (std::size_t c = 1; c <= 3; ++c)
        worst_field = std::max(worst_field, std::abs(ra[k][c] - rb[k][c]));
      for (std::size_t c = 7; c <= 9; ++c)
        worst_rate = std::max(worst_rate, std::abs(ra[k][c] - rb[k][c]));
    }
    INFO(frame << ": worst field difference " << worst_field << " T, rate " << worst_rate);
    // Two double paths of ~40 roundings each on components <= 2|B|: 128 eps |B|.
    CHECK(worst_field <= 128 * std::numeric_limits<double>::epsilon() * K);
    // The IGRF rate is a central difference (h = 2^-9 s): truncation h^2/6 |B| (2w)^3 for a
    // dipole, and the difference of two fields' rounding over 2h: 128 eps |B| / 2h.
    const double h = 1.0 / 512;
    CHECK(worst_rate <= h * h / 6 * K * 8 * w * w * w +
                            128 * std::numeric_limits<double>::epsilon() * K / (2 * h));
  }
}

TEST_CASE("IGRF rows equal the library's model_field_O", "[cli][igrf]") {
  const process_result r = run_process(
      csv_app, {"--model", "igrf", "--epoch", "2003.7", "--samples", "50", "--dt", "97"});
  REQUIRE(r.status == 0);
  CHECK(r.err.empty());
  const auto model = dipole::make_igrf_model<double>(2003.7);
  REQUIRE(model.ok());
  const dipole::orbit_params<double> p = dipole::report_case<double>();
  for (const auto& row : rows_of(r.out)) {
    const Eigen::Vector3d B = dipole::model_field_O(p, model.value, row[0]);
    CHECK(row[1] == B[0]);  // the same operations: bit for bit
    CHECK(row[2] == B[1]);
    CHECK(row[3] == B[2]);
  }
}

TEST_CASE("compare: the dipole errors along the report's orbit", "[cli][igrf]") {
  temp_dir dir;
  const process_result r =
      run_process(csv_app, {"--compare", "--compare-series", dir.file("series.csv")});
  REQUIRE(r.status == 0);
  CHECK(r.err.empty());
  const auto lines = lines_of(r.out);
  REQUIRE(lines.size() == 7);  // title, orbit, blank, header, rule, two dipoles
  CHECK(lines[0].find("degree 13, epoch 2025.00") != std::string::npos);
  CHECK(lines[5].find("the report's dipole | 7.943e+15 | 11.70 | -90.00 |") != std::string::npos);
  CHECK(lines[6].find("IGRF-14 dipole of the epoch") != std::string::npos);
  const auto series = rows_of(slurp(dir.file("series.csv")));
  REQUIRE(series.size() == 54000);
  // Any centred dipole misses the real field by ~10 deg RMS along a polar orbit.
  double sum2 = 0, worst = 0;
  for (const auto& row : series) {
    sum2 += row[1] * row[1];
    worst = std::max(worst, row[1]);
  }
  const double rms = std::sqrt(sum2 / double(series.size()));
  CHECK(rms > 5);
  CHECK(rms < 20);
  CHECK(worst > rms);
  // The series and the table agree: the table's RMS direction error, printed to 2 decimals.
  std::vector<std::string> cells;
  std::istringstream row(lines[5]);
  for (std::string cell; std::getline(row, cell, '|');) cells.push_back(cell);
  REQUIRE(cells.size() >= 6);
  CHECK(std::abs(std::strtod(cells[5].c_str(), nullptr) - rms) <= 0.005);

  // Degree 1: the epoch's own dipole is the IGRF, so its errors vanish.
  const process_result d1 = run_process(csv_app, {"--compare", "--max-degree", "1"});
  REQUIRE(d1.status == 0);
  CHECK(lines_of(d1.out)[6].find("| 0.00 | 0.00 | 0 | 0 | 0.0 | 0.0 |") != std::string::npos);
}

TEST_CASE("an epoch after 2030 warns and still runs", "[cli][igrf]") {
  const process_result r = run_process(csv_app, {"--epoch", "2032.5", "--samples", "2"});
  CHECK(r.status == 0);
  CHECK(lines_of(r.out).size() == 3);
  const auto err = lines_of(r.err);
  REQUIRE(err.size() == 1);
  CHECK(err[0].find("warning") != std::string::npos);
  CHECK(err[0].find("2032.5") != std::string::npos);
}

}  // namespace test_cli
