// dipole/io/write_behind.hpp: writeback is started for a regular file only, when asked (output_target
// asks when it replaces an existing file), a step at a time, and a failure of it is returned,
// not swallowed; and the row stream over it still writes every byte.
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <string>

#include "dipole/io/output_target.hpp"
#include "dipole/io/row_stream.hpp"
#include "dipole/io/write_behind.hpp"
#include "support/catch.hpp"
#include "support/temp_file.hpp"
#include "support/text_file.hpp"

using dipole::io::write_behind;
using dipole::io::writeback;

using dipole::test::temp_file;

namespace {

// Writes `n` bytes of `c` to fd; true if all were written.
bool write_bytes(int fd, std::size_t n, char c) {
  const std::string s(n, c);
  return dipole::io::write_all(fd, s.data(), s.size()) == 0;
}

}  // namespace

TEST_CASE("write_behind: only a regular file has writeback started", "[write_behind]") {
#if defined(__linux__) && defined(SYNC_FILE_RANGE_WRITE)
  const temp_file f("write-behind");
  REQUIRE(f.fd >= 0);
  CHECK(write_behind(f.fd).active());
  CHECK_FALSE(write_behind(f.fd, writeback::deferred).active());  // left to the kernel
#endif
  int p[2];
  REQUIRE(pipe(p) == 0);
  const write_behind on_pipe(p[1]);
  CHECK_FALSE(on_pipe.active());  // sync_file_range would fail with ESPIPE
  close(p[0]);
  close(p[1]);
  const int null_fd = open("/dev/null", O_WRONLY | O_CLOEXEC);
  REQUIRE(null_fd >= 0);
  CHECK_FALSE(write_behind(null_fd).active());
  close(null_fd);
}

TEST_CASE("output_target: writeback as written only when an existing file is replaced",
          "[write_behind]") {
  char dir_tmpl[] = "/tmp/dipole-write-behind-dir-XXXXXX";
  REQUIRE(mkdtemp(dir_tmpl) != nullptr);
  const std::string dir = dir_tmpl, path = dir + "/out.csv";
  std::string error;
  {
    dipole::io::output_target fresh;
    REQUIRE(fresh.open(path, error));
    CHECK(fresh.writeback_policy() == writeback::deferred);  // a new file: nothing forces it
    REQUIRE(write_bytes(fresh.fd(), 10, 'a'));
    REQUIRE(fresh.commit(error, false));
  }
  {
    dipole::io::output_target replacing;
    REQUIRE(replacing.open(path, error));
    CHECK(replacing.writeback_policy() == writeback::as_written);  // rename would flush it
    replacing.abandon();
    CHECK(replacing.writeback_policy() == writeback::deferred);
  }
  CHECK(dipole::test::slurp(path) == std::string(10, 'a'));  // abandoned: the file untouched
  for (const char* other : {"-", "/dev/null"}) {
    CAPTURE(other);
    dipole::io::output_target target;
    REQUIRE(target.open(other, error));
    CHECK(target.writeback_policy() == writeback::deferred);
  }
  unlink(path.c_str());
  rmdir(dir.c_str());
}

#if defined(__linux__) && defined(SYNC_FILE_RANGE_WRITE)
TEST_CASE("write_behind: writeback starts a step at a time, from the offset it began at",
          "[write_behind]") {
  const temp_file f("write-behind");
  REQUIRE(f.fd >= 0);
  REQUIRE(write_bytes(f.fd, 100, 'h'));  // a header before the stream: the range starts at 100
  constexpr std::size_t step = 4096;
  write_behind behind(f.fd, writeback::as_written, step);
  for (int k = 0; k < 5; ++k) {
    REQUIRE(write_bytes(f.fd, 3000, 'r'));
    CHECK(behind.wrote(3000) == 0);  // every range it names is inside the file
  }
}

TEST_CASE("write_behind: a failure to start writeback is returned", "[write_behind]") {
  temp_file f("write-behind");
  REQUIRE(f.fd >= 0);
  constexpr std::size_t step = 4096;
  write_behind behind(f.fd, writeback::as_written, step);
  REQUIRE(behind.active());
  REQUIRE(write_bytes(f.fd, step, 'r'));
  close(f.fd);  // sync_file_range on it now fails (EBADF), as it would on a disk error
  f.fd = -1;
  CHECK(behind.wrote(step - 1) == 0);  // less than a step: no call yet
  CHECK(behind.wrote(1) == EBADF);     // a step: the call, and its failure
}
#endif

TEST_CASE("the row stream writes every block to a regular file, whatever the thread count",
          "[write_behind]") {
  // Rows of 16 bytes; enough of them for several blocks and several writeback steps.
  const std::int64_t rows = std::int64_t(3 * write_behind::default_step_bytes / 16) + 7;
  auto encode_range = [](std::int64_t k_begin, std::int64_t k_end, char* out) {
    for (std::int64_t k = k_begin; k < k_end; ++k) {
      for (int d = 14; d >= 0; --d) out[14 - d] = char('0' + (k >> (2 * d)) % 4);  // base 4
      out[15] = '\n';
      out += 16;
    }
    return out;
  };
  std::string expected;
  {
    char row[16];
    for (std::int64_t k = 0; k < rows; ++k) expected.append(row, encode_range(k, k + 1, row));
  }
  for (int threads : {1, 2}) {
    for (writeback when : {writeback::deferred, writeback::as_written}) {
      CAPTURE(threads, when == writeback::as_written);
      const temp_file f("write-behind");
      REQUIRE(f.fd >= 0);
      CHECK(dipole::io::stream_encoded_ranges(
                f.fd, rows, 16, threads, encode_range, [](std::int64_t) {}, when) == 0);
      CHECK(dipole::test::slurp(f.path) == expected);
    }
  }
}
