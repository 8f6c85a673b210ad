# Turns NOAA's coefficient file data/WMM2025.COF into include/dipole/detail/wmm2025_coefficients.hpp.
#
#   cmake -DIN=data/WMM2025.COF -DOUT=include/dipole/detail/wmm2025_coefficients.hpp \
#         -P scripts/gen_wmm_header.cmake
#
# The numbers are copied as text (each becomes a long double literal), so nothing is rounded
# here; the header is checked in, and ctest regenerates it and compares (tests/CMakeLists.txt).
# The rows are laid out as the IGRF table's (g and h rows for n = 1..12, m = 0..n, h only for
# m > 0, each with its value at the one epoch then its SV), so that one synthesis reads both.
# The file's layout is checked: a first line "2025.0 WMM-2025 date", 90 rows "n m g h dg dh" in
# the order n = 1..12, m = 0..n, then two lines of 9s. Anything else stops with an error.
cmake_minimum_required(VERSION 3.21)
include("${CMAKE_CURRENT_LIST_DIR}/gen_header_common.cmake")

if(NOT DEFINED IN OR NOT DEFINED OUT)
  message(FATAL_ERROR "usage: cmake -DIN=<WMM2025.COF> -DOUT=<header> -P gen_wmm_header.cmake")
endif()

set(_max_degree 12)
set(_epoch "2025.0")

file(STRINGS "${IN}" _lines)
list(LENGTH _lines _num_lines)
math(EXPR _num_pairs "(${_max_degree} + 1) * (${_max_degree} + 2) / 2 - 1")  # 90 (n, m) pairs
math(EXPR _expect_lines "${_num_pairs} + 3")
if(NOT _num_lines EQUAL _expect_lines)
  message(FATAL_ERROR "${IN}: expected ${_expect_lines} lines (1 header + ${_num_pairs} rows + 2 end), found ${_num_lines}")
endif()


list(GET _lines 0 _head)
_split("${_head}" _fields)
list(GET _fields 0 _tok)
list(GET _fields 1 _name)
if(NOT _tok STREQUAL _epoch OR NOT _name STREQUAL "WMM-2025")
  message(FATAL_ERROR "${IN}:1: expected '${_epoch} WMM-2025 <date>', got '${_head}'")
endif()
math(EXPR _end1 "${_num_pairs} + 1")
math(EXPR _end2 "${_num_pairs} + 2")
foreach(_end ${_end1} ${_end2})
  list(GET _lines ${_end} _l)
  if(NOT _l MATCHES "^9+$")
    math(EXPR _lineno "${_end} + 1")
    message(FATAL_ERROR "${IN}:${_lineno}: expected the end line of 9s, got '${_l}'")
  endif()
endforeach()


# A decimal token of the file as a long double literal.
function(_literal tok lineno out)
  if(NOT tok MATCHES "^-?[0-9]+(\\.[0-9]+)?$")
    message(FATAL_ERROR "${IN}:${lineno}: '${tok}' is not a decimal number")
  endif()
  if(NOT tok MATCHES "\\.")
    string(APPEND tok ".0")
  endif()
  set(${out} "${tok}L" PARENT_SCOPE)
endfunction()

set(_kinds "")
set(_degrees "")
set(_orders "")
set(_values "")
set(_rows 0)
set(_li 1)
foreach(_n RANGE 1 ${_max_degree})
  foreach(_m RANGE 0 ${_n})
    list(GET _lines ${_li} _line)
    math(EXPR _lineno "${_li} + 1")
    _split("${_line}" _fields)
    list(LENGTH _fields _nf)
    if(NOT _nf EQUAL 6)
      message(FATAL_ERROR "${IN}:${_lineno}: ${_nf} fields, expected 6 (n m g h dg dh)")
    endif()
    list(GET _fields 0 _fn)
    list(GET _fields 1 _fm)
    if(NOT _fn STREQUAL "${_n}" OR NOT _fm STREQUAL "${_m}")
      message(FATAL_ERROR "${IN}:${_lineno}: row '${_fn} ${_fm}', expected '${_n} ${_m}'")
    endif()
    list(GET _fields 2 _g)
    list(GET _fields 3 _h)
    list(GET _fields 4 _dg)
    list(GET _fields 5 _dh)
    _literal("${_g}" ${_lineno} _g)
    _literal("${_h}" ${_lineno} _h)
    _literal("${_dg}" ${_lineno} _dg)
    _literal("${_dh}" ${_lineno} _dh)
    string(APPEND _kinds "'g', ")
    string(APPEND _degrees "${_n}, ")
    string(APPEND _orders "${_m}, ")
    string(APPEND _values "    ${_g}, ${_dg},  // g ${_n} ${_m}\n")
    math(EXPR _rows "${_rows} + 1")
    if(_m GREATER 0)
      string(APPEND _kinds "'h', ")
      string(APPEND _degrees "${_n}, ")
      string(APPEND _orders "${_m}, ")
      string(APPEND _values "    ${_h}, ${_dh},  // h ${_n} ${_m}\n")
      math(EXPR _rows "${_rows} + 1")
    elseif(NOT _h STREQUAL "0.0L" OR NOT _dh STREQUAL "0.0L")
      message(FATAL_ERROR "${IN}:${_lineno}: h and dh/dt must be 0 for m = 0")
    endif()
    math(EXPR _li "${_li} + 1")
  endforeach()
endforeach()

_wrap("${_kinds}" _kinds_w)
_wrap("${_degrees}" _degrees_w)
_wrap("${_orders}" _orders_w)

file(WRITE "${OUT}" "#pragma once
// GENERATED from data/WMM2025.COF by scripts/gen_wmm_header.cmake: do not edit.
// ctest (wmm2025_header_is_current) regenerates it and fails if it differs.
//
// The World Magnetic Model 2025 Gauss coefficients, Schmidt semi-normalised, in nT, and their
// secular variation in nT/yr, exactly as printed in NOAA's coefficient file (NOAA NCEI and BGS,
// WMM2025 release of 11/13/2024, public domain; provenance in data/PROVENANCE.md). One epoch,
// 2025.0; reference radius 6371.2 km. Laid out as the IGRF table: one row per g or h.

// The layout below is the generator's; clang-format leaves it alone.
// clang-format off
namespace dipole::detail {

/// Number of rows: g and h for n = 1..${_max_degree}, m = 0..n (h only for m > 0).
inline constexpr int wmm2025_num_rows = ${_rows};
/// One model epoch, 2025.0; each row holds its value [nT] then its SV [nT/yr].
inline constexpr int wmm2025_num_epochs = 1;
inline constexpr int wmm2025_num_columns = 2;
inline constexpr int wmm2025_epoch_year = 2025;
/// Highest degree in the table.
inline constexpr int wmm2025_max_degree = ${_max_degree};

/// 'g' or 'h' for each row.
inline constexpr char wmm2025_kind[wmm2025_num_rows] = {
${_kinds_w}};
/// Degree n of each row.
inline constexpr unsigned char wmm2025_degree[wmm2025_num_rows] = {
${_degrees_w}};
/// Order m of each row.
inline constexpr unsigned char wmm2025_order[wmm2025_num_rows] = {
${_orders_w}};

/// Row-major, two per row: the value at 2025.0 [nT], then the SV [nT/yr].
inline constexpr long double wmm2025_values_nT[wmm2025_num_rows * wmm2025_num_columns] = {
${_values}};

}  // namespace dipole::detail
// clang-format on
")

if(DEFINED CHECK_AGAINST)
  file(READ "${OUT}" _fresh)
  file(READ "${CHECK_AGAINST}" _checked_in)
  if(NOT _fresh STREQUAL _checked_in)
    message(FATAL_ERROR "${CHECK_AGAINST} is out of date with ${IN}; regenerate it with\n"
      "  cmake -DIN=data/WMM2025.COF -DOUT=include/dipole/detail/wmm2025_coefficients.hpp "
      "-P scripts/gen_wmm_header.cmake")
  endif()
  message(STATUS "${CHECK_AGAINST} matches ${IN}")
endif()
