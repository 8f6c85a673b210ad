# Turns NOAA's coefficient file data/WMMHR2025.COF into the header
# dipole/detail/wmmhr2025_coefficients.hpp, which the build writes into its own tree when the
# CMake option DIPOLE_WMMHR is on (CMakeLists.txt; too large to keep in the sources: 17955 rows).
#
#   cmake -DIN=data/WMMHR2025.COF -DOUT=<header> -P cmake/dipoleGenWmmhrHeader.cmake
#
# As gen_wmm_header.cmake does for WMM2025: the numbers are copied as text (each becomes a long
# double literal), so nothing is rounded here; the rows are laid out as the IGRF table's (g and
# h rows for n = 1..133, m = 0..n, h only for m > 0, each with its value at the one epoch then
# its SV). The file's layout is checked: a first line "2025.0 WMMHR-2025 date", 9044 rows
# "n m g h dg dh" in the order n = 1..133, m = 0..n, then two lines of 9s. Anything else stops
# with an error naming the line. Linear in the file's size (a loop over its lines, the output
# written in blocks), so a configure takes about a second.
cmake_minimum_required(VERSION 3.21)

if(NOT DEFINED IN OR NOT DEFINED OUT)
  message(FATAL_ERROR "usage: cmake -DIN=<WMMHR2025.COF> -DOUT=<header> -P dipoleGenWmmhrHeader.cmake")
endif()

set(_max_degree 133)
file(STRINGS "${IN}" _lines)
list(LENGTH _lines _num_lines)
math(EXPR _num_pairs "(${_max_degree} + 1) * (${_max_degree} + 2) / 2 - 1")
math(EXPR _expect_lines "${_num_pairs} + 3")
if(NOT _num_lines EQUAL _expect_lines)
  message(FATAL_ERROR "${IN}: expected ${_expect_lines} lines (1 header + ${_num_pairs} rows + 2 end), found ${_num_lines}")
endif()

set(_num "-?[0-9]+\\.[0-9]+")
math(EXPR _last_row "${_num_pairs} + 1")  # the line of the last row
set(_kinds "")
set(_degrees "")
set(_orders "")
set(_values "")
set(_block "")
set(_rows 0)
set(_lineno 0)
set(_n 1)
set(_m 0)
foreach(_line IN LISTS _lines)
  math(EXPR _lineno "${_lineno} + 1")
  if(_lineno EQUAL 1)
    if(NOT _line MATCHES "^ *2025\\.0 +WMMHR-2025 +[0-9/]+ *$")
      message(FATAL_ERROR "${IN}:1: expected '2025.0 WMMHR-2025 <date>', got '${_line}'")
    endif()
    continue()
  endif()
  if(_lineno GREATER _last_row)
    if(NOT _line MATCHES "^9+$")
      message(FATAL_ERROR "${IN}:${_lineno}: expected the end line of 9s, got '${_line}'")
    endif()
    continue()
  endif()
  if(NOT _line MATCHES "^ *([0-9]+) +([0-9]+) +(${_num}) +(${_num}) +(${_num}) +(${_num}) *$")
    message(FATAL_ERROR "${IN}:${_lineno}: expected 'n m g h dg dh' (decimals), got '${_line}'")
  endif()
  set(_g "${CMAKE_MATCH_3}")
  set(_h "${CMAKE_MATCH_4}")
  set(_dg "${CMAKE_MATCH_5}")
  set(_dh "${CMAKE_MATCH_6}")
  if(NOT CMAKE_MATCH_1 EQUAL _n OR NOT CMAKE_MATCH_2 EQUAL _m)
    message(FATAL_ERROR "${IN}:${_lineno}: row '${CMAKE_MATCH_1} ${CMAKE_MATCH_2}', expected '${_n} ${_m}'")
  endif()
  string(APPEND _block "    ${_g}L, ${_dg}L,  // g ${_n} ${_m}\n")
  string(APPEND _kinds "'g',")
  string(APPEND _degrees "${_n},")
  string(APPEND _orders "${_m},")
  math(EXPR _rows "${_rows} + 1")
  if(_m GREATER 0)
    string(APPEND _block "    ${_h}L, ${_dh}L,  // h ${_n} ${_m}\n")
    string(APPEND _kinds "'h',")
    string(APPEND _degrees "${_n},")
    string(APPEND _orders "${_m},")
    math(EXPR _rows "${_rows} + 1")
  elseif(NOT _h MATCHES "^-?0\\.0+$" OR NOT _dh MATCHES "^-?0\\.0+$")
    message(FATAL_ERROR "${IN}:${_lineno}: h and dh/dt must be 0 for m = 0")
  endif()
  if(_m EQUAL _n)
    # One degree done: its rows join the values (the blocks keep the appends short) and the
    # index arrays get a line break.
    string(APPEND _values "${_block}")
    set(_block "")
    string(APPEND _kinds "\n")
    string(APPEND _degrees "\n")
    string(APPEND _orders "\n")
    math(EXPR _n "${_n} + 1")
    set(_m 0)
  else()
    math(EXPR _m "${_m} + 1")
  endif()
endforeach()

set(_tmp "${OUT}.tmp")
file(WRITE "${_tmp}" "#pragma once
// GENERATED from data/WMMHR2025.COF by cmake/dipoleGenWmmhrHeader.cmake at configure time (CMake
// option DIPOLE_WMMHR): do not edit.
//
// The high-resolution World Magnetic Model 2025 (WMMHR2025, NOAA NCEI and BGS, release of
// 11/13/2024, public domain; provenance in data/PROVENANCE.md): Schmidt semi-normalised Gauss
// coefficients to degree 133 in nT (the core field to degree 15 with its secular variation in
// nT/yr, the crustal field above it, static), exactly as printed in NOAA's file. One epoch,
// 2025.0; reference radius 6371.2 km. Laid out as the IGRF table: one row per g or h.

// clang-format off
namespace dipole::detail {

/// Number of rows: g and h for n = 1..${_max_degree}, m = 0..n (h only for m > 0).
inline constexpr int wmmhr2025_num_rows = ${_rows};
/// One model epoch, 2025.0; each row holds its value [nT] then its SV [nT/yr].
inline constexpr int wmmhr2025_num_epochs = 1;
inline constexpr int wmmhr2025_num_columns = 2;
inline constexpr int wmmhr2025_epoch_year = 2025;
/// Highest degree in the table.
inline constexpr int wmmhr2025_max_degree = ${_max_degree};

/// 'g' or 'h' for each row.
inline constexpr char wmmhr2025_kind[wmmhr2025_num_rows] = {
${_kinds}};
/// Degree n of each row.
inline constexpr unsigned char wmmhr2025_degree[wmmhr2025_num_rows] = {
${_degrees}};
/// Order m of each row.
inline constexpr unsigned char wmmhr2025_order[wmmhr2025_num_rows] = {
${_orders}};

/// Row-major, two per row: the value at 2025.0 [nT], then the SV [nT/yr].
inline constexpr long double wmmhr2025_values_nT[wmmhr2025_num_rows * wmmhr2025_num_columns] = {
${_values}};

}  // namespace dipole::detail
// clang-format on
")
# Replaced only if it changed, so that a re-configure does not rebuild every user of it.
file(COPY_FILE "${_tmp}" "${OUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${_tmp}")
