# Turns the IAGA release table data/igrf14coeffs.txt into
# include/dipole/detail/igrf14_coefficients.hpp.
#
#   cmake -DIN=data/igrf14coeffs.txt -DOUT=include/dipole/detail/igrf14_coefficients.hpp \
#         -P scripts/gen_igrf_header.cmake
#
# The numbers are copied as text (each becomes a long double literal), so nothing is rounded
# here; the header is checked in, and ctest regenerates it and compares (tests/CMakeLists.txt).
# The table's layout is checked: two comment lines, two header lines whose epochs must be
# 1900.0 ... 2025.0 every 5 years then "2025-30", and 195 rows "g|h n m" + 26 values + SV in the
# order n = 1..13, m = 0..n, g before h. Anything else stops with an error.
cmake_minimum_required(VERSION 3.21)
include("${CMAKE_CURRENT_LIST_DIR}/gen_header_common.cmake")

if(NOT DEFINED IN OR NOT DEFINED OUT)
  message(FATAL_ERROR "usage: cmake -DIN=<igrf14coeffs.txt> -DOUT=<header> -P gen_igrf_header.cmake")
endif()

set(_first_epoch 1900)
set(_step 5)
set(_num_epochs 26)
set(_max_degree 13)

file(STRINGS "${IN}" _lines)
list(LENGTH _lines _num_lines)
if(NOT _num_lines EQUAL 199)
  message(FATAL_ERROR "${IN}: expected 199 lines (4 header + 195 rows), found ${_num_lines}")
endif()


# Header line 4: "g/h n m 1900.0 ... 2025.0 2025-30".
list(GET _lines 3 _epoch_line)
_split("${_epoch_line}" _fields)
list(LENGTH _fields _nf)
math(EXPR _expect "3 + ${_num_epochs} + 1")
if(NOT _nf EQUAL _expect)
  message(FATAL_ERROR "${IN}: epoch line has ${_nf} fields, expected ${_expect}")
endif()
foreach(_k RANGE 0 25)
  math(EXPR _idx "3 + ${_k}")
  math(EXPR _year "${_first_epoch} + ${_step} * ${_k}")
  list(GET _fields ${_idx} _tok)
  if(NOT _tok STREQUAL "${_year}.0")
    message(FATAL_ERROR "${IN}: epoch ${_k} is '${_tok}', expected ${_year}.0")
  endif()
endforeach()
list(GET _fields 29 _tok)
if(NOT _tok STREQUAL "2025-30")
  message(FATAL_ERROR "${IN}: last column is '${_tok}', expected the SV column 2025-30")
endif()

# The expected (kind, n, m) sequence.
set(_expected "")
foreach(_n RANGE 1 ${_max_degree})
  foreach(_m RANGE 0 ${_n})
    list(APPEND _expected "g:${_n}:${_m}")
    if(_m GREATER 0)
      list(APPEND _expected "h:${_n}:${_m}")
    endif()
  endforeach()
endforeach()

set(_kinds "")
set(_degrees "")
set(_orders "")
set(_values "")
set(_row 0)
math(EXPR _last_line "${_num_lines} - 1")
foreach(_li RANGE 4 ${_last_line})
  list(GET _lines ${_li} _line)
  _split("${_line}" _fields)
  list(LENGTH _fields _nf)
  math(EXPR _lineno "${_li} + 1")
  if(NOT _nf EQUAL 30)
    message(FATAL_ERROR "${IN}:${_lineno}: ${_nf} fields, expected 30")
  endif()
  list(GET _fields 0 _kind)
  list(GET _fields 1 _n)
  list(GET _fields 2 _m)
  list(GET _expected ${_row} _want)
  if(NOT "${_kind}:${_n}:${_m}" STREQUAL _want)
    message(FATAL_ERROR "${IN}:${_lineno}: row '${_kind} ${_n} ${_m}', expected '${_want}'")
  endif()
  string(APPEND _kinds "'${_kind}', ")
  string(APPEND _degrees "${_n}, ")
  string(APPEND _orders "${_m}, ")
  set(_vals "")
  foreach(_c RANGE 3 29)
    list(GET _fields ${_c} _tok)
    if(NOT _tok MATCHES "^-?[0-9]+(\\.[0-9]+)?$")
      message(FATAL_ERROR "${IN}:${_lineno}: field ${_c} '${_tok}' is not a decimal number")
    endif()
    if(NOT _tok MATCHES "\\.")
      string(APPEND _tok ".0")  # "-31543" would be an integer literal
    endif()
    string(APPEND _vals "${_tok}L, ")
  endforeach()
  _wrap("${_vals}" _vals_w)
  string(APPEND _values "    // ${_kind} ${_n} ${_m}: 1900.0 ... 2025.0 [nT], SV [nT/yr]\n${_vals_w}")
  math(EXPR _row "${_row} + 1")
endforeach()
list(LENGTH _expected _num_rows)
if(NOT _row EQUAL _num_rows)
  message(FATAL_ERROR "${IN}: ${_row} rows, expected ${_num_rows}")
endif()

_wrap("${_kinds}" _kinds_w)
_wrap("${_degrees}" _degrees_w)
_wrap("${_orders}" _orders_w)

math(EXPR _num_cols "${_num_epochs} + 1")
file(WRITE "${OUT}" "#pragma once
// GENERATED from data/igrf14coeffs.txt by scripts/gen_igrf_header.cmake: do not edit.
// ctest (igrf14_header_is_current) regenerates it and fails if it differs.
//
// The IGRF-14 Gauss coefficients, Schmidt semi-normalised, in nT, exactly as printed in the
// IAGA release table (IAGA Working Group V-MOD, doi:10.5281/zenodo.14012302; provenance in
// data/PROVENANCE.md). Reference radius 6371.2 km. Use them through the set dipole::igrf14
// (dipole/igrf_coefficients.hpp).

// The layout below is the generator's; clang-format leaves it alone.
// clang-format off
namespace dipole::igrf_data {

/// Number of rows of the table: g and h for n = 1..13, m = 0..n (h only for m > 0).
inline constexpr int igrf14_num_rows = ${_num_rows};
/// Number of model epochs: ${_first_epoch}.0, ${_first_epoch}.0 + ${_step}, ..., 2025.0.
inline constexpr int igrf14_num_epochs = ${_num_epochs};
/// Columns per row: the ${_num_epochs} epochs [nT], then the 2025-2030 secular variation [nT/yr].
inline constexpr int igrf14_num_columns = ${_num_cols};
/// First epoch [year] and the spacing of the epochs [years].
inline constexpr int igrf14_first_epoch_year = ${_first_epoch};
inline constexpr int igrf14_epoch_step_years = ${_step};
/// Highest degree in the table.
inline constexpr int igrf14_max_degree = ${_max_degree};

/// 'g' or 'h' for each row, in the table's order.
inline constexpr char igrf14_kind[igrf14_num_rows] = {
${_kinds_w}};
/// Degree n of each row.
inline constexpr unsigned char igrf14_degree[igrf14_num_rows] = {
${_degrees_w}};
/// Order m of each row.
inline constexpr unsigned char igrf14_order[igrf14_num_rows] = {
${_orders_w}};

/// Row-major, igrf14_num_columns per row: values at each epoch [nT], then the SV [nT/yr].
inline constexpr long double igrf14_values_nT[igrf14_num_rows * igrf14_num_columns] = {
${_values}};

}  // namespace dipole::igrf_data
// clang-format on
")

# With -DCHECK_AGAINST=<checked-in header>: fail if the freshly generated OUT differs from it.
if(DEFINED CHECK_AGAINST)
  file(READ "${OUT}" _fresh)
  file(READ "${CHECK_AGAINST}" _checked_in)
  if(NOT _fresh STREQUAL _checked_in)
    message(FATAL_ERROR "${CHECK_AGAINST} is out of date with ${IN}; regenerate it with\n"
      "  cmake -DIN=data/igrf14coeffs.txt -DOUT=include/dipole/detail/igrf14_coefficients.hpp "
      "-P scripts/gen_igrf_header.cmake")
  endif()
  message(STATUS "${CHECK_AGAINST} matches ${IN}")
endif()
