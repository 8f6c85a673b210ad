#pragma once
// The ISS example element set, and building valid TLE lines after an edit, for the parser's and
// the element set's tests: the checksum rule written here independently of the parser
// (dipole/tle.hpp).

#include <cstddef>
#include <string>
#include <utility>

namespace dipole::test {

/// The ISS element set used as the example of the format in many references (2008-09-20).
inline const std::string iss_name = "ISS (ZARYA)";
inline const std::string iss1 =
    "1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927";
inline const std::string iss2 =
    "2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537";

/// The line with its column-69 checksum set: the digits of columns 1-68 summed, '-' as 1,
/// modulo 10 (Hoots and Roehrich 1980, Spacetrack Report #3).
inline std::string with_checksum(std::string line) {
  int sum = 0;
  for (std::size_t i = 0; i < 68; ++i) {
    if (line[i] >= '0' && line[i] <= '9') sum += line[i] - '0';
    if (line[i] == '-') sum += 1;
  }
  line[68] = static_cast<char>('0' + sum % 10);
  return line;
}

/// The line with `text` written from column `column` (1-based) on, checksum recomputed.
inline std::string edited(std::string line, int column, const std::string& text) {
  line.replace(static_cast<std::size_t>(column - 1), text.size(), text);
  return with_checksum(line);
}

/// The line with column `column` (1-based) set to c, checksum recomputed.
inline std::string edited(std::string line, int column, char c) {
  return edited(std::move(line), column, std::string(1, c));
}

}  // namespace dipole::test
