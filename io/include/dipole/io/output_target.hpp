#pragma once
// Where the CSV goes: stdout, or a file replaced atomically. A regular (or new) file is
// written to a temporary in the same directory and renamed into place only after the last row
// is on disk, so an error or a signal never leaves a partial file and never touches an existing
// one. Anything else (a device such as /dev/full, a FIFO) is written directly: it cannot be
// replaced, and renaming over it would be wrong.

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "dipole/io/write_behind.hpp"

namespace dipole::io {

namespace detail {
// The temporaries' paths, for the signal handler (unlink(2) is async-signal-safe). A few
// slots, since one run may write two files (--compare with --compare-series).
constexpr int max_pending_temps = 4;
struct pending_temp {
  char path[4096];
  volatile sig_atomic_t active;
};
inline pending_temp pending_temps[max_pending_temps];

extern "C" inline void remove_temps_and_reraise(int sig) {
  for (auto& t : pending_temps)
    if (t.active) ::unlink(t.path);
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

// Blocks SIGINT, SIGTERM and SIGHUP for its lifetime, so that creating a temporary and
// registering it for the handler happen as one step.
class signal_block {
 public:
  signal_block() {
    sigset_t set;
    sigemptyset(&set);
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&set, sig);
    ::sigprocmask(SIG_BLOCK, &set, &old_);
  }
  ~signal_block() { ::sigprocmask(SIG_SETMASK, &old_, nullptr); }
  signal_block(const signal_block&) = delete;
  signal_block& operator=(const signal_block&) = delete;

 private:
  sigset_t old_;
};

void install_temp_handlers();
}  // namespace detail

class output_target {
 public:
  output_target() = default;
  output_target(const output_target&) = delete;
  output_target& operator=(const output_target&) = delete;
  ~output_target() { abandon(); }

  /// Opens stdout (path empty or "-") or prepares `path`. On failure returns false with a
  /// one-line reason in `error`.
  bool open(const std::string& path, std::string& error) {
    if (path.empty() || path == "-") {
      fd_ = STDOUT_FILENO;
      return true;
    }
    final_path_ = path;
    struct stat st {};
    const bool exists = ::stat(path.c_str(), &st) == 0;
    if (exists && S_ISDIR(st.st_mode)) {
      error = "'" + path + "' is a directory";
      return false;
    }
    if (exists && !S_ISREG(st.st_mode)) {  // a device or FIFO: write through
      fd_ = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
      if (fd_ < 0) return fail(error, "cannot open");
      owns_fd_ = true;
      return true;
    }
    temp_path_ = path + ".tmp.XXXXXX";
    if (temp_path_.size() >= sizeof detail::pending_temps[0].path) {
      error = "output path is too long";
      return false;
    }
    detail::install_temp_handlers();
    const detail::signal_block blocked;  // create and register as one step
    for (int k = 0; k < detail::max_pending_temps && slot_ < 0; ++k)
      if (!detail::pending_temps[k].active) slot_ = k;
    if (slot_ < 0) {
      temp_path_.clear();
      error = "too many output files at once";
      return false;
    }
    fd_ = ::mkstemp(temp_path_.data());
    if (fd_ < 0) {
      slot_ = -1;
      temp_path_.clear();
      return fail(error, "cannot create a temporary file beside");
    }
    owns_fd_ = true;
    replaces_file_ = exists;
    std::memcpy(detail::pending_temps[slot_].path, temp_path_.c_str(), temp_path_.size() + 1);
    detail::pending_temps[slot_].active = 1;
    // Keep the existing file's permissions; a new file gets 0666 less the umask, as a shell
    // redirection would.
    mode_t mode = 0;
    if (exists) {
      mode = st.st_mode & 07777;
    } else {
      const mode_t mask = ::umask(0);
      ::umask(mask);
      mode = 0666 & ~mask;
    }
    ::fchmod(fd_, mode);
    return true;
  }

  int fd() const noexcept { return fd_; }
  /// as_written when the temporary will be renamed over an existing file: that rename would
  /// otherwise write all of it back, serially, at the end (ext4's auto_da_alloc; see
  /// write_behind.hpp). deferred for a new file, stdout or a device.
  writeback writeback_policy() const noexcept {
    return replaces_file_ ? writeback::as_written : writeback::deferred;
  }
  const std::string& display_name() const noexcept {
    static const std::string stdout_name = "standard output";
    return final_path_.empty() ? stdout_name : final_path_;
  }

  /// After the last row: close and rename into place, after an fsync if `durable`. Without it
  /// the replacement is still atomic for every reader and against every error or signal of
  /// this process; the fsync adds durability across a power loss, for ~10-30 ms a file.
  /// False with a reason on failure, in which case nothing is left behind.
  bool commit(std::string& error, bool durable) {
    if (!owns_fd_) return true;
    if (durable && !temp_path_.empty() && ::fsync(fd_) != 0) return fail(error, "cannot sync");
    const int fd = fd_;
    fd_ = -1;
    owns_fd_ = false;
    if (::close(fd) != 0) return fail(error, "cannot close");
    if (!temp_path_.empty()) {
      if (::rename(temp_path_.c_str(), final_path_.c_str()) != 0)
        return fail(error, "cannot rename the temporary file onto");
      release_slot();
      temp_path_.clear();
    }
    return true;
  }

  /// Removes the temporary (if any) and closes; the destination is untouched.
  void abandon() noexcept {
    if (owns_fd_) ::close(fd_);
    owns_fd_ = false;
    replaces_file_ = false;
    fd_ = -1;
    if (!temp_path_.empty()) {
      ::unlink(temp_path_.c_str());
      release_slot();
      temp_path_.clear();
    }
  }

 private:
  void release_slot() noexcept {
    if (slot_ >= 0) detail::pending_temps[slot_].active = 0;
    slot_ = -1;
  }
  bool fail(std::string& error, const char* what) {
    const int e = errno;
    error = std::string(what) + " '" + final_path_ + "': " + std::strerror(e);
    abandon();
    return false;
  }

  int fd_ = -1;
  bool owns_fd_ = false;
  bool replaces_file_ = false;  ///< the temporary will replace an existing regular file
  std::string final_path_;
  std::string temp_path_;
  int slot_ = -1;  ///< this target's entry in detail::pending_temps, or -1
};

/// After a failed write of errno `err` to `out`: the output is abandoned (no partial file), a
/// closed pipe (| head) ends the program quietly with 128 + SIGPIPE, anything else is one line
/// "program: cannot write NAME: reason" and exit status 1.
int abandon_after_write_error(const char* program, output_target& out, int err);

}  // namespace dipole::io
