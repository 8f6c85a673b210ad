#pragma once
// Whole files and their lines, for tests that compare what the apps wrote.

#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace dipole::test {

/// The bytes of the file at `path` (empty if it cannot be opened).
inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// Writes `text` to the file at `path`, replacing it (the tests' inputs).
inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}

/// The lines of `text`, without their '\n'.
inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

}  // namespace dipole::test
