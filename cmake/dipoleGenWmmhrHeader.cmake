# Turns NOAA's coefficient file data/WMMHR2025.COF into the header
# dipole/detail/wmmhr2025_coefficients.hpp, which the build writes into its own tree when the
# CMake option DIPOLE_WMMHR is on (CMakeLists.txt; too large to keep in the sources: 17955 rows).
#
#   cmake -DIN=data/WMMHR2025.COF -DOUT=<header> -P cmake/dipoleGenWmmhrHeader.cmake
#
# As for WMM2025 (scripts/gen_wmm_header.cmake), the file is read, checked (each bad line stops
# with an error naming it) and laid out as the IGRF table's rows by cmake/dipoleCofTable.cmake:
# the numbers copied as text, nothing rounded. Linear in the file's size, so a configure takes
# about a second; the index lists keep one line per degree.
cmake_minimum_required(VERSION 3.21)

if(NOT DEFINED IN OR NOT DEFINED OUT)
  message(FATAL_ERROR "usage: cmake -DIN=<WMMHR2025.COF> -DOUT=<header> -P dipoleGenWmmhrHeader.cmake")
endif()

include("${CMAKE_CURRENT_LIST_DIR}/dipoleCofTable.cmake")

set(_max_degree 133)
dipole_read_cof("${IN}" ${_max_degree} "2025.0" "WMMHR-2025" _cof)
dipole_cof_declarations(wmmhr2025 ${_max_degree} ${_cof_rows} "${_cof_kinds}" "${_cof_degrees}"
                        "${_cof_orders}" "${_cof_values}" _declarations)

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
${_declarations}")
# Replaced only if it changed, so that a re-configure does not rebuild every user of it.
file(COPY_FILE "${_tmp}" "${OUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${_tmp}")
