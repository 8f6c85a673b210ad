#pragma once
// The "vs=<baseline>[,<another>]" labels of the benchmark programs that print their own ratios
// (bench_igrf.cpp, bench_sh_model.cpp): each benchmark's label, and the baselines a label names.

#include <algorithm>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace dipole::bench {

/// Each registered benchmark's label, by name ("" where it has no baseline).
inline std::map<std::string, std::string>& labels() {
  static std::map<std::string, std::string> l;
  return l;
}

/// The benchmark names after "vs=" in `label`, split at the commas (none for "" or "vs=").
inline std::vector<std::string> baselines_of(const std::string& label) {
  std::vector<std::string> out;
  for (std::size_t from = 3; from < label.size();) {
    const std::size_t comma = std::min(label.find(',', from), label.size());
    out.push_back(label.substr(from, comma - from));
    from = comma + 1;
  }
  return out;
}

}  // namespace dipole::bench
