// dipole/io/npy_writer.hpp: the bytes against the .npy 1.0 layout (numpy.lib.format), the count
// patched in place, the faults; and, when Python's numpy is there, the file read back by numpy.
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "dipole/io/npy_writer.hpp"
#include "support/catch.hpp"
#include "support/run_process.hpp"
#include "support/temp_file.hpp"
#include "support/text_file.hpp"

using dipole::io::npy_field;
using dipole::io::npy_type;
using dipole::io::npy_writer;
using dipole::test::slurp;

using dipole::test::temp_file;

namespace {

const std::vector<npy_field> utc_and_x = {{"utc", npy_type::datetime64_us},
                                          {"x_T", npy_type::float64}};

// The little-endian bytes of a 64-bit pattern, written out by hand from the pattern.
std::string le_bytes(std::uint64_t bits) {
  std::string s;
  for (int k = 0; k < 8; ++k) s += char((bits >> (8 * k)) & 0xFF);
  return s;
}

}  // namespace

TEST_CASE("the .npy 1.0 header: magic, version, length, dict, 64-byte alignment", "[npy]") {
  const std::string h = dipole::io::npy_header(utc_and_x, 3);
  REQUIRE(h.size() > 10);
  CHECK(h.substr(0, 8) == std::string("\x93NUMPY\x01\x00", 8));
  const std::size_t len = std::size_t(std::uint8_t(h[8])) | std::size_t(std::uint8_t(h[9])) << 8;
  CHECK(len + 10 == h.size());
  CHECK(h.size() % 64 == 0);
  CHECK(h.back() == '\n');
  const std::string dict =
      "{'descr': [('utc', '<M8[us]'), ('x_T', '<f8')], 'fortran_order': False, 'shape': (3,), }";
  CHECK(h.substr(10, dict.size()) == dict);
  // After the dict only spaces, then the newline.
  CHECK(h.find_first_not_of(' ', 10 + dict.size()) == h.size() - 1);
  // The same length for any count up to 20 digits, so it can be rewritten in place.
  CHECK(dipole::io::npy_header(utc_and_x, 0).size() == h.size());
  CHECK(dipole::io::npy_header(utc_and_x, 18446744073709551615u).size() == h.size());
}

TEST_CASE("names that a Python literal would misread are refused", "[npy]") {
  std::string error;
  CHECK(dipole::io::npy_check_fields(utc_and_x, error));
  for (const char* bad : {"", "it's", "back\\slash", "tab\there"}) {
    INFO(bad);
    error.clear();
    CHECK_FALSE(dipole::io::npy_check_fields({{bad, npy_type::float64}}, error));
    CHECK(error.find("allowed") != std::string::npos);
  }
  CHECK_FALSE(
      dipole::io::npy_check_fields({{"a", npy_type::float64}, {"a", npy_type::float64}}, error));
  CHECK_FALSE(dipole::io::npy_check_fields({}, error));
}

TEST_CASE("records stream after the header, and an unknown count is patched in at the end",
          "[npy]") {
  temp_file f("npy");
  REQUIRE(f.fd >= 0);
  {
    npy_writer w(f.fd, utc_and_x, {}, 16);  // a 16-byte buffer: a flush after every record
    REQUIRE(w.begin() == 0);
    // 2025-01-01T00:00:00Z is 1735689600 s after 1970-01-01 (20089 days of 86400 s).
    const std::int64_t t0_us = std::int64_t(20089) * 86400 * 1000000;
    w.datetime64_us(t0_us);
    w.float64(1.0);
    REQUIRE(w.end_row() == 0);
    w.datetime64_us(t0_us + 1);
    w.float64(-2.5e-5);
    REQUIRE(w.end_row() == 0);
    w.datetime64_us(-1);  // 1969-12-31T23:59:59.999999
    w.float64(0.1);
    REQUIRE(w.end_row() == 0);
    REQUIRE(w.finish() == 0);
  }
  const std::string bytes = slurp(f.path);
  const std::string header = dipole::io::npy_header(utc_and_x, 3);
  REQUIRE(bytes.size() == header.size() + 3 * 16);
  CHECK(bytes.substr(0, header.size()) == header);
  // 1735689600000000 us = 0x00062A99_BA0C6000; 1.0 = 0x3FF0...; -2.5e-5 = 0xBEFA36E2EB1C432D;
  // 0.1 = 0x3FB999999999999A (IEEE 754 binary64 patterns).
  const std::string data = le_bytes(0x00062A99BA0C6000u) + le_bytes(0x3FF0000000000000u) +
                           le_bytes(0x00062A99BA0C6001u) + le_bytes(0xBEFA36E2EB1C432Du) +
                           le_bytes(0xFFFFFFFFFFFFFFFFu) + le_bytes(0x3FB999999999999Au);
  CHECK(bytes.substr(header.size()) == data);

#ifdef DIPOLE_NUMPY_PYTHON
  // numpy, an independent reader, sees the dtype and the values.
  const std::string code =
      "import sys, numpy as np\n"
      "a = np.load(sys.argv[1])\n"
      "print(a.dtype.names, a['utc'].dtype, a.shape)\n"
      "print(' '.join(str(v) for v in a['utc']))\n"
      "print(' '.join(repr(float(v)) for v in a['x_T']))\n";
  const dipole::test::process_result r =
      dipole::test::run_process(DIPOLE_NUMPY_PYTHON, {"-c", code, f.path});
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out ==
        "('utc', 'x_T') datetime64[us] (3,)\n"
        "2025-01-01T00:00:00.000000 2025-01-01T00:00:00.000001 1969-12-31T23:59:59.999999\n"
        "1.0 -2.5e-05 0.1\n");
#endif
}

TEST_CASE("faults: a pipe needs the count up front, a wrong count, a full disk", "[npy]") {
  int p[2];
  REQUIRE(pipe(p) == 0);
  {
    npy_writer w(p[1], utc_and_x);  // no count: it would have to seek back
    CHECK(w.begin() == ESPIPE);
  }
  {
    npy_writer w(p[1], utc_and_x, 1);  // the count known: a pipe is fine
    CHECK(w.begin() == 0);
    w.datetime64_us(0);
    w.float64(0);
    CHECK(w.end_row() == 0);
    CHECK(w.finish() == 0);
  }
  {
    npy_writer w(p[1], utc_and_x, 2);  // announced 2, wrote 0: refused
    CHECK(w.begin() == 0);
    CHECK(w.finish() == EINVAL);
  }
  close(p[0]);
  close(p[1]);
  const int full = open("/dev/full", O_WRONLY);
  if (full >= 0) {
    npy_writer w(full, utc_and_x, 1);
    CHECK(w.begin() == ENOSPC);
    close(full);
  }
}
