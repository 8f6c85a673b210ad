#pragma once
// NumPy's .npy format, version 1.0, streamed: a one-dimensional array of a little-endian
// structured dtype, one field per column, so `np.load(f)["Hx_T"]` gives a column.
//
// The layout (numpy.lib.format, "The .npy format", version 1.0):
//   "\x93NUMPY", the bytes 1 and 0 (version 1.0), the header's length as a little-endian
//   uint16, then the header: an ASCII Python dict literal
//   {'descr': [('t_s', '<f8'), ...], 'fortran_order': False, 'shape': (N,), }
//   padded with spaces and ended by '\n' so that the data starts at a multiple of 64 bytes;
//   then the N records, packed, each field little-endian.
// As numpy's own writer does, the padding leaves room for a 21-digit count, so the header has
// the same length whatever N is: when N is not known in advance the header is written with
// N = 0 and rewritten in place at the end (which needs a seekable file; to a pipe, N must be
// known up front).

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dipole/io/csv_writer.hpp"  // write_all

namespace dipole::io {

/// The field types: float64 ('<f8'), datetime64[us] ('<M8[us]'), microseconds since
/// 1970-01-01T00:00:00 as an int64 (UTC without leap seconds, as numpy counts), and int64
/// ('<i8', a catalogue number).
enum class npy_type { float64, datetime64_us, int64 };

struct npy_field {
  std::string name;
  npy_type type = npy_type::float64;
};

/// Every field type takes 8 bytes.
inline constexpr std::size_t npy_field_bytes = 8;
/// The room the header keeps for the row count: numpy's GROWTH_AXIS_MAX_DIGITS.
inline constexpr std::size_t npy_count_digits = 21;
/// The header (magic included) ends on a multiple of this, so the data is aligned.
inline constexpr std::size_t npy_alignment = 64;

inline const char* npy_descr(npy_type t) noexcept {
  return t == npy_type::datetime64_us ? "<M8[us]" : t == npy_type::int64 ? "<i8" : "<f8";
}

/// One float64 field per column of a CSV header line ("a,b,c\n" or without the '\n'), named
/// as the columns.
std::vector<npy_field> npy_fields_of_csv_header(const std::string& header);

/// The header for `rows` records: magic, version, length and the padded dict. Its length is
/// the same for every `rows`. Assumes npy_check_fields(fields) passed.
std::string npy_header(const std::vector<npy_field>& fields, std::uint64_t rows);

/// The names must be non-empty, unique, printable ASCII without quote or backslash (they go
/// into a Python literal unescaped), and the header must fit version 1.0's 65535 bytes.
/// Returns false with a one-line reason.
bool npy_check_fields(const std::vector<npy_field>& fields, std::string& error);

/// Little-endian encoders of one value; each returns the end of the 8 bytes written.
inline char* npy_put_uint64(char* out, std::uint64_t bits) noexcept {
  for (int k = 0; k < 8; ++k) out[k] = char((bits >> (8 * k)) & 0xFF);
  return out + 8;
}
char* npy_put_float64(char* out, double v) noexcept;
inline char* npy_put_datetime64_us(char* out, std::int64_t us_since_1970) noexcept {
  return npy_put_uint64(out, std::uint64_t(us_since_1970));  // two's complement, as int64
}
inline char* npy_put_int64(char* out, std::int64_t v) noexcept {
  return npy_put_uint64(out, std::uint64_t(v));  // two's complement
}

/// Streams an .npy file to `fd` (not owned): begin(), the records (through the buffered
/// float64()/datetime64_us()/end_row(), or written to fd by the caller and counted with
/// add_rows_written()), then finish(). Errors are errno values; 0 is success.
class npy_writer {
 public:
  /// `fields` must pass npy_check_fields. `rows`: the record count, if known in advance.
  npy_writer(int fd, std::vector<npy_field> fields, std::optional<std::uint64_t> rows = {},
             std::size_t buffer_bytes = std::size_t(1) << 20)
      : fd_(fd),
        fields_(std::move(fields)),
        known_(rows.has_value()),
        expected_(rows.value_or(0)),
        row_bytes_(fields_.size() * npy_field_bytes),
        cap_(buffer_bytes < row_bytes_ ? row_bytes_ : buffer_bytes),
        buf_(new char[cap_]) {}
  npy_writer(const npy_writer&) = delete;
  npy_writer& operator=(const npy_writer&) = delete;

  std::size_t row_bytes() const noexcept { return row_bytes_; }
  std::size_t header_bytes() const { return npy_header(fields_, 0).size(); }

  /// Writes the header. Without a known count the file must be seekable: ESPIPE otherwise.
  int begin() {
    if (!known_) {
      const off_t at = ::lseek(fd_, 0, SEEK_CUR);
      if (at < 0) return errno;    // ESPIPE for a pipe
      if (at != 0) return EINVAL;  // the header is rewritten at offset 0
    }
    return write_all(fd_, npy_header(fields_, expected_).data(), header_bytes());
  }

  /// The fields of one record, in order, then end_row().
  void float64(double v) noexcept { len_ = std::size_t(npy_put_float64(at(), v) - buf_.get()); }
  void datetime64_us(std::int64_t us) noexcept {
    len_ = std::size_t(npy_put_datetime64_us(at(), us) - buf_.get());
  }
  /// Ends a record; flushes when the buffer has no room for another. 0 or an errno.
  int end_row() noexcept {
    ++rows_;
    if (cap_ - len_ >= row_bytes_) return 0;
    return flush();
  }
  /// Counts `n` records the caller wrote to fd itself, after begin() and any buffered ones
  /// (call flush() before writing to fd directly).
  void add_rows_written(std::uint64_t n) noexcept { rows_ += n; }

  int flush() noexcept {
    const int err = write_all(fd_, buf_.get(), len_);
    len_ = 0;
    return err;
  }
  /// Flushes and, if the count was not known, rewrites the header with it. EINVAL if a count
  /// given in advance was not the count written (the file would be corrupt).
  int finish() {
    if (const int err = flush()) return err;
    if (known_) return expected_ == rows_ ? 0 : EINVAL;
    const std::string header = npy_header(fields_, rows_);
    std::size_t done = 0;
    while (done < header.size()) {
      const ssize_t n = ::pwrite(fd_, header.data() + done, header.size() - done, off_t(done));
      if (n < 0) {
        if (errno == EINTR) continue;
        return errno;
      }
      done += std::size_t(n);
    }
    return 0;
  }

 private:
  char* at() noexcept { return buf_.get() + len_; }

  int fd_;
  std::vector<npy_field> fields_;
  bool known_;              ///< the count was given in advance ...
  std::uint64_t expected_;  ///< ... and is this
  std::size_t row_bytes_;
  std::size_t cap_;
  std::unique_ptr<char[]> buf_;
  std::size_t len_ = 0;
  std::uint64_t rows_ = 0;
};

}  // namespace dipole::io
