# dipole_bench_igrf: ns per point of the IGRF-14 synthesis, float and double, with GeographicLib's
# MagneticModel::FieldGeocentric on the same points as the baseline (Debian libgeographiclib-dev).
# bench/run runs it with the other dipole_bench* programs.
add_executable(dipole_bench_igrf "${CMAKE_CURRENT_LIST_DIR}/bench_igrf.cpp")
target_link_libraries(dipole_bench_igrf PRIVATE dipole::dipole benchmark::benchmark)
# The batch as dipole.field runs it (dipole/io/field_evaluator.hpp).
target_link_libraries(dipole_bench_igrf PRIVATE dipole::io)
dipole_set_warnings(dipole_bench_igrf)

find_library(DIPOLE_GEOGRAPHICLIB_LIBRARY NAMES GeographicLib Geographic)
find_path(DIPOLE_GEOGRAPHICLIB_INCLUDE_DIR GeographicLib/MagneticModel.hpp)
if(DIPOLE_GEOGRAPHICLIB_LIBRARY AND DIPOLE_GEOGRAPHICLIB_INCLUDE_DIR)
  target_include_directories(dipole_bench_igrf SYSTEM PRIVATE
    "${DIPOLE_GEOGRAPHICLIB_INCLUDE_DIR}")
  target_link_libraries(dipole_bench_igrf PRIVATE "${DIPOLE_GEOGRAPHICLIB_LIBRARY}")
  target_compile_definitions(dipole_bench_igrf PRIVATE
    DIPOLE_BENCH_GEOGRAPHICLIB_DIR="${PROJECT_SOURCE_DIR}/tests/data/geographiclib")
else()
  message(WARNING "GeographicLib not found (Debian: libgeographiclib-dev): "
    "dipole_bench_igrf runs without its baseline")
endif()
