#pragma once
// Starts the kernel's writeback of a regular file's data while the rest is still being
// produced (Linux: sync_file_range(SYNC_FILE_RANGE_WRITE), which queues the dirty pages for the
// disk and returns without waiting for them).
//
// Why: output_target replaces a file by a temporary renamed over it, and when the rename
// replaces an existing file, ext4 (auto_da_alloc) allocates and submits every still-delayed
// block of the temporary inside rename(2), serially, after the last row (~10 ms for a 7.5 MB
// CSV). Writeback started as the data is written moves that work to the writer, overlapped
// with the other threads' encoding, and leaves rename only the tail. It waits for nothing, so
// it neither weakens the atomic replacement nor replaces --sync's fsync. For a new file nothing
// forces the writeback before the process ends (the kernel's flusher does it later), so there
// it is left to the kernel (writeback::deferred): started early it would only add its work to
// the run, and bind a long run to the disk's speed rather than the page cache's.
//
// Only for a regular file: a pipe, a FIFO or a device (/dev/null, /dev/full) has no page cache
// to write back (the call would fail with ESPIPE), so nothing is done for them; nor on systems
// without sync_file_range. On a regular file any failure (EIO, ENOSPC) is an output error, as a
// failed write(2) is.

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstdint>

namespace dipole::io {

/// When a file's data starts on its way to the disk.
enum class writeback {
  deferred,    ///< when the kernel chooses: nothing is done here
  as_written,  ///< a step at a time as it is written (a file that replaces another)
};

class write_behind {
 public:
  /// Bytes written between two starts of writeback: a few row_stream blocks, so the calls are
  /// few, and small against a 54 000-row CSV, so little is left to the rename.
  static constexpr std::size_t default_step_bytes = std::size_t(1) << 20;

  /// For the bytes written to `fd` from its current offset on.
  explicit write_behind(int fd, [[maybe_unused]] writeback when = writeback::as_written,
                        std::size_t step_bytes = default_step_bytes) noexcept
      : fd_(fd), step_(step_bytes) {
#if defined(__linux__) && defined(SYNC_FILE_RANGE_WRITE)
    if (when != writeback::as_written) return;
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) return;
    const off_t at = ::lseek(fd, 0, SEEK_CUR);
    if (at < 0) return;
    start_ = end_ = std::int64_t(at);
    active_ = true;
#endif
  }

  /// Whether writeback is started at all (as_written, a regular file, Linux).
  bool active() const noexcept { return active_; }

  /// After `n` more bytes were written at the end of what came before: starts the writeback of
  /// what has not been started, once that is a step or more. 0, or the errno of the failure.
  int wrote(std::size_t n) noexcept {
    end_ += std::int64_t(n);
    if (!active_ || end_ - start_ < std::int64_t(step_)) return 0;
    return start_writeback();
  }

 private:
  int start_writeback() noexcept {
#if defined(__linux__) && defined(SYNC_FILE_RANGE_WRITE)
    while (::sync_file_range(fd_, off_t(start_), off_t(end_ - start_), SYNC_FILE_RANGE_WRITE) !=
           0) {
      if (errno != EINTR) return errno;
    }
    start_ = end_;
#endif
    return 0;
  }

  [[maybe_unused]] int fd_;  // unused without sync_file_range
  std::size_t step_;
  bool active_ = false;
  std::int64_t start_ = 0;  ///< the first byte whose writeback is not started
  std::int64_t end_ = 0;    ///< the end of what was written
};

}  // namespace dipole::io
