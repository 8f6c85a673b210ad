#pragma once
// A CSV writer at the formatting limit: every number in shortest round-trip form (the bytes of
// std::to_chars, written by format_shortest in less time) into one large buffer,
// written with write(2). No iostream and no locale, so every number reads back exactly.

#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstring>
#include <memory>
#include <string_view>

#include "dipole/io/shortest_double.hpp"

namespace dipole::io {

/// Writes all `n` bytes at `data` to `fd`, retrying short writes and EINTR. Returns 0, or the
/// errno of the failed write.
int write_all(int fd, const char* data, std::size_t n) noexcept;

class csv_writer {
 public:
  /// Writes to the open file descriptor `fd` (not owned). The buffer is allocated once here.
  explicit csv_writer(int fd, std::size_t buffer_bytes = std::size_t(1) << 20)
      : fd_(fd), buf_(new char[buffer_bytes]), cap_(buffer_bytes) {}
  csv_writer(const csv_writer&) = delete;
  csv_writer& operator=(const csv_writer&) = delete;

  /// Room for one row of up to `max_row_bytes`; flushes first if needed. False on a write
  /// error (see error()).
  bool reserve(std::size_t max_row_bytes) noexcept {
    return cap_ - len_ >= max_row_bytes || flush();
  }
  /// Appends a double in shortest round-trip form (at most 24 characters). Call reserve() first.
  void number(double v) noexcept {
    len_ = std::size_t(format_shortest(buf_.get() + len_, v) - buf_.get());
  }
  void put(char c) noexcept { buf_[len_++] = c; }
  void text(std::string_view s) noexcept {
    std::memcpy(buf_.get() + len_, s.data(), s.size());
    len_ += s.size();
  }
  /// Appends a row of doubles separated by commas, ended by '\n'.
  bool row(const double* values, std::size_t count) noexcept {
    if (!reserve(max_row_chars(count))) return false;
    len_ = std::size_t(format_row(buf_.get() + len_, values, count) - buf_.get());
    return true;
  }
  /// Writes out the buffer, retrying short writes and EINTR. False on error, with errno kept.
  bool flush() noexcept {
    const int err = write_all(fd_, buf_.get(), len_);
    if (err) {
      error_ = err;
      return false;
    }
    len_ = 0;
    return true;
  }
  /// The errno of the first failed write, or 0.
  int error() const noexcept { return error_; }

  /// The longest shortest-form double: "-2.2250738585072014e-308" is 24 characters.
  static constexpr std::size_t max_number_chars = format_shortest_max_chars;
  /// The most a row of `count` numbers can take, commas and newline included.
  static constexpr std::size_t max_row_chars(std::size_t count) noexcept {
    return count * (max_number_chars + 1);
  }
  /// Formats a row of `count` doubles, comma-separated and ended by '\n', at `out`, which has
  /// room for max_row_chars(count); returns the end of the row.
  static char* format_row(char* out, const double* values, std::size_t count) noexcept {
    for (std::size_t k = 0; k < count; ++k) {
      if (k) *out++ = ',';
      out = format_shortest(out, values[k]);
    }
    *out++ = '\n';
    return out;
  }

 private:
  int fd_;
  std::unique_ptr<char[]> buf_;
  std::size_t cap_;
  std::size_t len_ = 0;
  int error_ = 0;
};

}  // namespace dipole::io
