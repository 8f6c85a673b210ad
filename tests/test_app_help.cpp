// --help, --version and command-line errors of every app, through the one routine they share
// (dipole/io/usage.hpp): the help is the flag table's, -h is --help, a write error is never silent,
// docs/cli.md (scripts/gen_cli_doc) is what the apps print, and the README's C++ examples are the
// ones the build compiles and runs (tests/consumer).
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "dipole/io/csv_cli.hpp"
#include "dipole/sh_model.hpp"
#include "support/catch.hpp"
#include "support/run_process.hpp"
#include "support/text_file.hpp"

#if !defined(DIPOLE_CSV_PATH) || !defined(DIPOLE_FIELD_EXE) || !defined(DIPOLE_BDOT_PATH) || \
    !defined(DIPOLE_TRACK_EXE) || !defined(DIPOLE_README_PATH) || !defined(DIPOLE_CLI_DOC_PATH)
#error \
    "DIPOLE_CSV_PATH, DIPOLE_FIELD_EXE, DIPOLE_BDOT_PATH, DIPOLE_TRACK_EXE, DIPOLE_README_PATH and DIPOLE_CLI_DOC_PATH must be set"
#endif

namespace test_app_help {

using dipole::test::lines_of;
using dipole::test::process_result;
using dipole::test::run_process;
using dipole::test::slurp;

namespace {

struct app_under_test {
  std::string name, path;
  std::vector<std::string> repeated;     ///< a command line that repeats a flag
  std::vector<std::string> before_help;  ///< a flag with a value other than its default
};

const std::vector<app_under_test>& apps() {
  static const std::vector<app_under_test> all = {
      {"dipole-csv", DIPOLE_CSV_PATH, {"--dt", "1", "--dt", "1"}, {"--dt", "5"}},
      {"dipole-field", DIPOLE_FIELD_EXE, {"--geodetic", "--geodetic"}, {"--max-degree", "3"}},
      {"bdot_example", DIPOLE_BDOT_PATH, {"--every=2", "--every", "2"}, {"--every", "3"}},
      {"dipole-track", DIPOLE_TRACK_EXE, {"--step", "1", "--step=1"}, {"--step", "5"}},
      {"dipole-calibrate", DIPOLE_CALIBRATE_EXE, {"--json", "--json"}, {"--model", "dipole"}},
  };
  return all;
}

// Runs `program` with standard output on `stdout_fd` (the caller keeps its own copy, or not)
// and standard input empty; returns the status (128 + signal if killed) and standard error.
process_result run_to_fd(const std::string& program, const std::vector<std::string>& args,
                         int stdout_fd) {
  char err_path[] = "/tmp/dipole-help-err-XXXXXX";
  const int err_fd = mkstemp(err_path);
  REQUIRE(err_fd >= 0);
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    const int in = open("/dev/null", O_RDONLY);
    if (in < 0) _exit(126);
    dup2(in, 0);
    dup2(stdout_fd, 1);
    dup2(err_fd, 2);
    signal(SIGPIPE, SIG_DFL);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(program.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(program.c_str(), argv.data());
    _exit(127);
  }
  int wstatus = 0;
  waitpid(pid, &wstatus, 0);
  close(err_fd);
  process_result r;
  r.status = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : 128 + WTERMSIG(wstatus);
  r.err = slurp(err_path);
  std::remove(err_path);
  return r;
}

// The text with every run of blanks and newlines made one space: what a wrapped line says.
std::string collapsed(const std::string& text) {
  std::string out;
  for (char c : text) {
    const bool blank = c == ' ' || c == '\n';
    if (blank && !out.empty() && out.back() == ' ') continue;
    out += blank ? ' ' : c;
  }
  return out;
}

}  // namespace

TEST_CASE("every app: --help and -h print the same generated text", "[cli][help]") {
  for (const auto& app : apps()) {
    INFO(app.name);
    const process_result help = run_process(app.path, {"--help"});
    CHECK(help.status == 0);
    CHECK(help.err.empty());
    // "Usage: APP [options]", or with the required input first (dipole-track).
    CHECK(help.out.rfind("Usage: " + app.name + " ", 0) == 0);
    CHECK(help.out.substr(0, help.out.find('\n')).find("[options]") != std::string::npos);
    CHECK(help.out.find("usage:") == std::string::npos);  // one spelling
    CHECK(help.out.find("\n  -h, --help ") != std::string::npos);
    CHECK(help.out.find("\n  --version ") != std::string::npos);
    CHECK(collapsed(help.out).find("a repeated option is an error") != std::string::npos);
    for (const auto& line : lines_of(help.out)) CHECK(line.size() <= 96);
    const process_result h = run_process(app.path, {"-h"});
    CHECK(h.status == 0);
    CHECK(h.out == help.out);
    // Flags before --help do not change the defaults it shows.
    std::vector<std::string> args = app.before_help;
    args.push_back("--help");
    const process_result after = run_process(app.path, args);
    CHECK(after.status == 0);
    CHECK(after.out == help.out);
  }
}

TEST_CASE("every app: --version prints one line with the library version", "[cli][help]") {
  for (const auto& app : apps()) {
    INFO(app.name);
    const process_result v = run_process(app.path, {"--version"});
    CHECK(v.status == 0);
    CHECK(v.err.empty());
    REQUIRE(lines_of(v.out).size() == 1);
    CHECK(v.out.rfind(app.name + " " + dipole::version_string, 0) == 0);
  }
}

TEST_CASE("every app: --help and --version to a full disk exit 1 with a message",
          "[cli][help][faults]") {
  const int full = open("/dev/full", O_WRONLY);
  REQUIRE(full >= 0);
  for (const auto& app : apps())
    for (const char* flag : {"--help", "-h", "--version"}) {
      INFO(app.name << " " << flag << " > /dev/full");
      const process_result r = run_to_fd(app.path, {flag}, full);
      CHECK(r.status == 1);
      const auto err = lines_of(r.err);
      REQUIRE(err.size() == 1);
      CHECK(err[0].rfind(app.name + ": ", 0) == 0);
      CHECK(err[0].find("No space left on device") != std::string::npos);
    }
  close(full);
}

TEST_CASE("every app: --help and --version to a closed pipe exit 141, quietly",
          "[cli][help][faults]") {
  for (const auto& app : apps())
    for (const char* flag : {"--help", "--version"}) {
      INFO(app.name << " " << flag << " | (closed)");
      int p[2];
      REQUIRE(pipe(p) == 0);
      close(p[0]);  // the reader is gone before the first byte
      const process_result r = run_to_fd(app.path, {flag}, p[1]);
      close(p[1]);
      CHECK(r.status == 128 + SIGPIPE);  // by SIGPIPE, or by EPIPE where the app ignores it
      CHECK(r.err.empty());
    }
}

TEST_CASE("every app: a repeated flag is an error, and a message points to --help once",
          "[cli][help]") {
  for (const auto& app : apps()) {
    INFO(app.name);
    const process_result twice = run_process(app.path, app.repeated);
    CHECK(twice.status == 2);
    CHECK(twice.out.empty());
    REQUIRE(lines_of(twice.err).size() == 1);
    CHECK(twice.err.find("is given twice; allowed: once") != std::string::npos);
    const process_result unknown = run_process(app.path, {"--frobnicate"});
    CHECK(unknown.status == 2);
    REQUIRE(lines_of(unknown.err).size() == 1);
    CHECK(unknown.err == app.name + ": unknown option '--frobnicate'; see --help\n");
  }
}

TEST_CASE("dipole-csv: --help lists every flag of the table with what the parser allows",
          "[cli][help]") {
  dipole::io::csv_request request;
  const std::vector<dipole::io::flag> flags = dipole::io::csv_flags(request);
  const std::string help = collapsed(run_process(DIPOLE_CSV_PATH, {"--help"}).out);
  REQUIRE(flags.size() >= 25);
  // "lo < X <= hi (unit)" or "an integer lo <= N <= hi (unit)", as the table states a range.
  struct stated_range {
    bool integer = false;
    std::string lo, lo_rel, hi_rel, hi;
  };
  auto range_of = [](const std::string& allowed, stated_range& r) {
    std::vector<std::string> w;
    std::istringstream in(allowed);
    for (std::string word; in >> word;) w.push_back(word);
    r.integer = w.size() > 2 && w[0] == "an" && w[1] == "integer";
    if (r.integer) w.erase(w.begin(), w.begin() + 2);
    auto relation = [](const std::string& x) { return x == "<" || x == "<="; };
    if (w.size() < 6 || !relation(w[1]) || !(w[2] == "X" || w[2] == "N") || !relation(w[3]) ||
        w[5].front() != '(')
      return false;
    r.lo = w[0];
    r.lo_rel = w[1];
    r.hi_rel = w[3];
    r.hi = w[4];
    return true;
  };
  int ranges = 0;
  for (const auto& f : flags) {
    INFO(f.name << ": " << f.allowed);
    CHECK(!f.description.empty());
    const std::string names = (f.short_name.empty() ? "" : f.short_name + ", ") + f.name +
                              (f.takes_value ? " " + f.value_name : "");
    CHECK(help.find(" " + names + " ") != std::string::npos);
    if (f.takes_value) CHECK(help.find(f.allowed) != std::string::npos);
    stated_range m;
    if (!range_of(f.allowed, m)) continue;
    ++ranges;
    // The bounds the help states are the ones the parser applies: each end accepted if the
    // help says "<=", refused if "<", and the next number outward refused.
    const bool integer = m.integer;
    const double lo = std::strtod(m.lo.c_str(), nullptr);
    const double hi = std::strtod(m.hi.c_str(), nullptr);
    auto text_of = [&](double v) {
      return integer ? std::to_string(static_cast<long long>(v)) : dipole::io::shortest(v);
    };
    const double below =
        integer ? lo - 1 : std::nextafter(lo, -std::numeric_limits<double>::infinity());
    const double above =
        integer ? hi + 1 : std::nextafter(hi, std::numeric_limits<double>::infinity());
    CHECK(f.store(text_of(lo)).empty() == (m.lo_rel == "<="));
    CHECK(f.store(text_of(hi)).empty() == (m.hi_rel == "<="));
    CHECK(!f.store(text_of(below)).empty());
    CHECK(!f.store(text_of(above)).empty());
  }
  CHECK(ranges >= 18);
  // The model's ranges are the coefficient set's.
  CHECK(help.find("--epoch YEAR") != std::string::npos);
  CHECK(help.find(std::to_string(dipole::igrf14.first_epoch_year) +
                  " <= X <= " + dipole::io::shortest(double(dipole::igrf14.valid_until_year))) !=
        std::string::npos);
  // Up to the run-time model's limit (a model file), each built-in set's own range named.
  CHECK(help.find("1 <= N <= " + std::to_string(dipole::sh_max_degree<double>) +
                  " (degree; igrf [1, " + std::to_string(dipole::igrf14.max_degree) +
                  "], wmm [1, " + std::to_string(dipole::wmm2025.max_degree) + "]") !=
        std::string::npos);
  CHECK(help.find(", a model file [1, its degree])") != std::string::npos);
  CHECK(help.find("wmm [" + std::to_string(dipole::wmm2025.first_epoch_year) + ", " +
                  dipole::io::shortest(double(dipole::wmm2025.valid_until_year)) + "]") !=
        std::string::npos);
}

#if defined(DIPOLE_HAS_WMMHR2025)
// docs/cli.md is the default build's reference (WMMHR2025 built in, the CMake option DIPOLE_WMMHR
// on; scripts/gen_cli_doc refuses a build without it): checked in such a build.
TEST_CASE("docs/cli.md holds each app's whole --help as the app prints it", "[cli][help][docs]") {
  // scripts/gen_cli_doc writes one block per app after a line "<!-- help: APP -->"; the block
  // must be the whole --help, so a flag added, removed or reworded fails here until the
  // reference is regenerated.
  const std::string doc = slurp(DIPOLE_CLI_DOC_PATH);
  REQUIRE(!doc.empty());
  for (const auto& app : apps()) {
    INFO(app.name << " (regenerate with scripts/gen_cli_doc)");
    const std::string help = run_process(app.path, {"--help"}).out;
    REQUIRE(!help.empty());
    const std::string marker = "<!-- help: " + app.name + " -->\n```\n";
    const std::size_t at = doc.find(marker);
    REQUIRE(at != std::string::npos);
    CHECK(doc.find(marker, at + 1) == std::string::npos);  // one block per app
    const std::size_t start = at + marker.size();
    const std::size_t end = doc.find("\n```\n", start);
    REQUIRE(end != std::string::npos);
    CHECK(doc.substr(start, end + 1 - start) == help);
  }
  // No block names an app that is not tested here.
  std::size_t blocks = 0;
  for (std::size_t at = doc.find("<!-- help: "); at != std::string::npos;
       at = doc.find("<!-- help: ", at + 1))
    ++blocks;
  CHECK(blocks == apps().size());
}
#else
// A build with DIPOLE_WMMHR=OFF: docs/cli.md (the default build's) names wmmhr and says that
// such a build has no wmmhr; the apps' --help must then name it nowhere, and refuse the word.
TEST_CASE("with DIPOLE_WMMHR off no --help offers wmmhr, as docs/cli.md says",
          "[cli][help][docs]") {
  const std::string doc = slurp(DIPOLE_CLI_DOC_PATH);
  CHECK(doc.find("`-DDIPOLE_WMMHR=OFF` has no `wmmhr` model word") != std::string::npos);
  CHECK(doc.find("one of dipole, igrf, wmm, wmmhr") != std::string::npos);
  for (const auto& app : apps()) {
    INFO(app.name);
    const std::string help = run_process(app.path, {"--help"}).out;
    REQUIRE(!help.empty());
    CHECK(doc.find("<!-- help: " + app.name + " -->") != std::string::npos);
    CHECK(help.find("wmmhr") == std::string::npos);
    CHECK(help.find("WMMHR2025") == std::string::npos);
  }
  const process_result r = run_process(DIPOLE_FIELD_EXE, {"--model", "wmmhr"});
  CHECK(r.status == 2);
  CHECK(r.err.find("--model") != std::string::npos);
}
#endif

namespace {
// The lines of `text` without their leading blanks, blank lines dropped: the same code
// indented differently (inside main in the example file) compares equal.
std::vector<std::string> code_lines(const std::string& text) {
  std::vector<std::string> out;
  for (const auto& line : lines_of(text)) {
    const std::size_t first = line.find_first_not_of(' ');
    if (first != std::string::npos) out.push_back(line.substr(first));
  }
  return out;
}
}  // namespace

TEST_CASE("the README's C++ examples are code the build compiles and runs", "[docs]") {
  // Each ```cpp block after a line "<!-- example: PATH -->" (PATH relative to the README) must
  // appear in PATH, line for line and in one piece; tests/consumer builds PATH against the
  // installed package and runs it, so the README's code compiles and gives what it says.
  const std::string readme_path = DIPOLE_README_PATH;
  const std::string root = readme_path.substr(0, readme_path.rfind('/') + 1);
  const std::string readme = slurp(readme_path);
  REQUIRE(!readme.empty());
  CHECK(readme.find("<!-- help: ") == std::string::npos);  // the flag reference is docs/cli.md
  const std::string marker = "<!-- example: ";
  int examples = 0;
  for (std::size_t at = readme.find(marker); at != std::string::npos;
       at = readme.find(marker, at + 1)) {
    const std::size_t path_start = at + marker.size();
    const std::size_t path_end = readme.find(" -->\n```cpp\n", path_start);
    REQUIRE(path_end != std::string::npos);
    const std::string path = readme.substr(path_start, path_end - path_start);
    const std::size_t start = readme.find('\n', readme.find("```cpp", path_end)) + 1;
    const std::size_t end = readme.find("\n```\n", start);
    REQUIRE(end != std::string::npos);
    const std::vector<std::string> block = code_lines(readme.substr(start, end + 1 - start));
    const std::vector<std::string> file = code_lines(slurp(root + path));
    INFO(path << ": the README's block\n" << readme.substr(start, end - start));
    REQUIRE(block.size() >= 3);
    REQUIRE(file.size() >= block.size());
    bool found = false;
    for (std::size_t k = 0; k + block.size() <= file.size() && !found; ++k)
      found = std::equal(block.begin(), block.end(), file.begin() + static_cast<std::ptrdiff_t>(k));
    CHECK(found);
    ++examples;
  }
  CHECK(examples >= 2);  // the real job (a TLE or an ephemeris) and the report's model
}

TEST_CASE("every relative link of the README and docs/ names a file that exists", "[docs]") {
  // Markdown links "](target)" outside code blocks; a URL ("scheme:") or a bare "#anchor" is
  // not a file. A file moved without its links fails here.
  namespace fs = std::filesystem;
  const fs::path root = fs::path(DIPOLE_README_PATH).parent_path();
  std::vector<fs::path> pages = {root / "README.md"};
  for (const fs::path& dir : {root / "docs", root / "docs" / "benchmarks"})
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.path().extension() == ".md") pages.push_back(entry.path());
  REQUIRE(pages.size() >= 10);
  int links = 0;
  for (const auto& page : pages) {
    bool in_code = false;
    for (const auto& line : lines_of(slurp(page.string()))) {
      if (line.rfind("```", 0) == 0) in_code = !in_code;
      if (in_code) continue;
      for (std::size_t at = line.find("]("); at != std::string::npos;
           at = line.find("](", at + 2)) {
        const std::size_t end = line.find(')', at + 2);
        if (end == std::string::npos) break;
        const std::string target = line.substr(at + 2, end - at - 2);
        const std::string file = target.substr(0, target.find('#'));
        if (file.empty() || file.find(':') != std::string::npos ||
            file.find(' ') != std::string::npos)
          continue;
        INFO(page.string() << ": " << target);
        CHECK(fs::exists(page.parent_path() / file));
        ++links;
      }
    }
  }
  CHECK(links >= 50);
}

}  // namespace test_app_help
