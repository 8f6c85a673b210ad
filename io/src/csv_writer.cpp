// The definitions of csv_writer.hpp's functions, compiled once into dipole::io.
#include "dipole/io/csv_writer.hpp"

namespace dipole::io {

int write_all(int fd, const char* data, std::size_t n) noexcept {
  std::size_t done = 0;
  while (done < n) {
    const ssize_t w = ::write(fd, data + done, n - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    done += std::size_t(w);
  }
  return 0;
}

}  // namespace dipole::io
