#pragma once
// A CSV writer at the formatting limit: std::to_chars into one large buffer, written with
// write(2). No iostream and no locale, so every number is shortest round-trip and reads back
// exactly.

#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstddef>
#include <cstring>
#include <memory>
#include <string_view>

namespace dipole::app {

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
    len_ = std::size_t(std::to_chars(buf_.get() + len_, buf_.get() + cap_, v).ptr - buf_.get());
  }
  void put(char c) noexcept { buf_[len_++] = c; }
  void text(std::string_view s) noexcept {
    std::memcpy(buf_.get() + len_, s.data(), s.size());
    len_ += s.size();
  }
  /// Appends a row of doubles separated by commas, ended by '\n'.
  bool row(const double* values, std::size_t count) noexcept {
    if (!reserve(count * max_number_chars + 1)) return false;
    for (std::size_t k = 0; k < count; ++k) {
      if (k) put(',');
      number(values[k]);
    }
    put('\n');
    return true;
  }
  /// Writes out the buffer, retrying short writes and EINTR. False on error, with errno kept.
  bool flush() noexcept {
    std::size_t done = 0;
    while (done < len_) {
      const ssize_t n = ::write(fd_, buf_.get() + done, len_ - done);
      if (n < 0) {
        if (errno == EINTR) continue;
        error_ = errno;
        return false;
      }
      done += std::size_t(n);
    }
    len_ = 0;
    return true;
  }
  /// The errno of the first failed write, or 0.
  int error() const noexcept { return error_; }

  /// The longest shortest-form double: "-2.2250738585072014e-308" is 24 characters.
  static constexpr std::size_t max_number_chars = 24;

 private:
  int fd_;
  std::unique_ptr<char[]> buf_;
  std::size_t cap_;
  std::size_t len_ = 0;
  int error_ = 0;
};

}  // namespace dipole::app
