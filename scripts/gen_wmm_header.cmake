# Turns NOAA's coefficient file data/WMM2025.COF into include/dipole/detail/wmm2025_coefficients.hpp.
#
#   cmake -DIN=data/WMM2025.COF -DOUT=include/dipole/detail/wmm2025_coefficients.hpp \
#         -P scripts/gen_wmm_header.cmake
#
# The header is checked in, and ctest regenerates it and compares (tests/CMakeLists.txt). The
# file is read, checked and laid out as the IGRF table's rows by cmake/dipoleCofTable.cmake (as
# for WMMHR2025): the numbers copied as text, nothing rounded, so that one synthesis reads both.
cmake_minimum_required(VERSION 3.21)
include("${CMAKE_CURRENT_LIST_DIR}/gen_header_common.cmake")
include("${CMAKE_CURRENT_LIST_DIR}/../cmake/dipoleCofTable.cmake")

if(NOT DEFINED IN OR NOT DEFINED OUT)
  message(FATAL_ERROR "usage: cmake -DIN=<WMM2025.COF> -DOUT=<header> -P gen_wmm_header.cmake")
endif()

set(_max_degree 12)
dipole_read_cof("${IN}" ${_max_degree} "2025.0" "WMM-2025" _cof)
# The checked-in header wraps the index lists at 96 columns (dipole_read_cof breaks them by degree).
foreach(_list kinds degrees orders)
  string(REPLACE "\n" "" _items "${_cof_${_list}}")
  string(REPLACE "," ", " _items "${_items}")
  _wrap("${_items}" _${_list}_w)
endforeach()
dipole_cof_declarations(wmm2025 ${_max_degree} ${_cof_rows} "${_kinds_w}" "${_degrees_w}"
                        "${_orders_w}" "${_cof_values}" _declarations)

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
${_declarations}")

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
