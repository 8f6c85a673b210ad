#pragma once
// A file in /tmp made with mkstemp, open for the test, closed and removed at scope exit.

#include <stdlib.h>
#include <unistd.h>

#include <string>

namespace dipole::test {

struct temp_file {
  std::string path;
  int fd = -1;
  /// `name` becomes /tmp/dipole-<name>-XXXXXX.
  explicit temp_file(const std::string& name) {
    std::string tmpl = "/tmp/dipole-" + name + "-XXXXXX";
    fd = mkstemp(tmpl.data());
    path = tmpl;
  }
  temp_file(const temp_file&) = delete;
  temp_file& operator=(const temp_file&) = delete;
  ~temp_file() {
    if (fd >= 0) close(fd);
    unlink(path.c_str());
  }
};

}  // namespace dipole::test
