// libFuzzer target: dipole-csv's argument parser. The input is split at NUL bytes into argv
// words. Beyond not crashing, it checks the parser's promises: an error is one non-empty line;
// an accepted command line lies within every documented range and either builds valid
// parameters or says why not.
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

  dipole::io::csv_options opt;
  const auto outcome = dipole::io::parse_csv_args(int(argv.size()), argv.data(), opt);
  using dipole::io::parse_status;
  if (outcome.status == parse_status::error) {
    if (outcome.message.empty() || outcome.message.find('\n') != std::string::npos) std::abort();
    return 0;
  }
  if (outcome.status != parse_status::run) return 0;
  if (!(opt.dt_s >= 1e-9 && opt.dt_s <= 1e6)) std::abort();
  if (opt.samples < 1 || opt.samples > dipole::io::max_samples) std::abort();
  if (opt.n < dipole::report_min_n || opt.n > dipole::report_max_n) std::abort();
  if (opt.r0_km && opt.altitude_km) std::abort();
  dipole::orbit_params<double> p;
  std::string error;
  const bool ok = dipole::io::build_params(opt, p, error);
  if (ok != dipole::validate(p).ok()) std::abort();
  if (!ok && (error.empty() || error.find('\n') != std::string::npos)) std::abort();
  return 0;
}
