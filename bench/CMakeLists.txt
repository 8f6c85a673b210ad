# Benchmarks: programs, not tests (STYLE.md; brief "Benchmarks are programs"). Built only with
# -DDIPOLE_BUILD_BENCH=ON. Each topic keeps its rules in its own file, included here.
find_package(benchmark REQUIRED)
if(NOT COMMAND dipole_set_warnings)
  include(dipoleWarnings)
endif()

include("${CMAKE_CURRENT_LIST_DIR}/igrf.cmake")
