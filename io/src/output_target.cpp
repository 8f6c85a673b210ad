// The definitions of output_target.hpp's functions, compiled once into dipole::io.
#include "dipole/io/output_target.hpp"

namespace dipole::io {

namespace detail {

void install_temp_handlers() {
  struct sigaction sa {};
  sa.sa_handler = remove_temps_and_reraise;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(sig, &sa, nullptr);
}

}  // namespace detail

}  // namespace dipole::io

namespace dipole::io {

int abandon_after_write_error(const char* program, output_target& out, int err) {
  out.abandon();
  if (err == EPIPE) return 128 + SIGPIPE;
  std::fprintf(stderr, "%s: cannot write %s: %s\n", program, out.display_name().c_str(),
               std::strerror(err));
  return 1;
}

}  // namespace dipole::io
