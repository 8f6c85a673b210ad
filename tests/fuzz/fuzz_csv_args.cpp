// libFuzzer target: dipole-csv's argument parser. The input is split at NUL bytes into argv
// words. Beyond not crashing, it checks the parser's promises: an error is one non-empty line;
// an accepted command line lies within every documented range and is a valid request, whose
// parameters the core accepts.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "dipole/io/csv_cli.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> words{"dipole-csv"};
  std::string current;
  for (std::size_t k = 0; k < size; ++k) {
    if (data[k] == 0) {
      words.push_back(current);
      current.clear();
    } else {
      current.push_back(char(data[k]));
    }
  }
  if (!current.empty()) words.push_back(current);
  std::vector<const char*> argv;
  for (const auto& w : words) argv.push_back(w.c_str());

  dipole::io::csv_request r;
  const auto outcome = dipole::io::parse_csv_args(int(argv.size()), argv.data(), r);
  using dipole::io::parse_status;
  if (outcome.status == parse_status::error) {
    if (outcome.message.empty() || outcome.message.find('\n') != std::string::npos) std::abort();
    // A refusal names a flag, never a placeholder of the request's message (unless the
    // command line itself wrote one, which a refusal may quote).
    bool typed_placeholder = false;
    for (const auto& w : words)
      typed_placeholder = typed_placeholder || w.find('{') != std::string::npos;
    if (!typed_placeholder && outcome.message.find("{0}") != std::string::npos) std::abort();
    return 0;
  }
  if (outcome.status != parse_status::run) return 0;
  if (!(r.dt_s >= 1e-9 && r.dt_s <= 1e6)) std::abort();
  if (r.samples < 1 || r.samples > dipole::io::max_samples) std::abort();
  if (r.n < dipole::report_min_n || r.n > dipole::report_max_n) std::abort();
  if (r.radius_m && r.altitude_m) std::abort();
  // An accepted command line is a valid request whose parameters the core accepts.
  if (!r.validate().ok()) std::abort();
  if (!dipole::validate(dipole::io::orbit_params_of(r)).ok()) std::abort();
  return 0;
}
