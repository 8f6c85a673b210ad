cmake_minimum_required(VERSION 3.21)

# The one version number lives in include/dipole/version.hpp.
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/include/dipole/version.hpp" _dipole_version_hpp)
foreach(_part MAJOR MINOR PATCH)
  string(REGEX MATCH "#define DIPOLE_VERSION_${_part} ([0-9]+)" _ "${_dipole_version_hpp}")
  set(_dipole_${_part} "${CMAKE_MATCH_1}")
endforeach()

project(dipole
  VERSION ${_dipole_MAJOR}.${_dipole_MINOR}.${_dipole_PATCH}
  DESCRIPTION "Earth's magnetic field along a satellite orbit, in the orbit frame"
  LANGUAGES CXX)

option(DIPOLE_BUILD_TESTS "Build the dipole tests" ${PROJECT_IS_TOP_LEVEL})
option(DIPOLE_BUILD_APPS "Build the dipole command-line apps" ${PROJECT_IS_TOP_LEVEL})
option(DIPOLE_INSTALL "Generate the dipole install and export rules" ${PROJECT_IS_TOP_LEVEL})
# Off: this build's programs run on any CPU of the target architecture (SSE2 on x86-64). On:
# this build's own apps, tests and benchmarks are compiled for the build machine's CPU (e.g.
# AVX2 and FMA for the lanes of dipole/igrf_batch.hpp). Not passed on to the library's users.
option(DIPOLE_NATIVE "Compile this build's own targets with -march=native" OFF)
if(DIPOLE_NATIVE)
  add_compile_options(-march=native)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

# Unversioned on purpose: Eigen 5.x rejects a request for 3.4 (docs/style.md, point 3).
find_package(Eigen3 REQUIRED NO_MODULE)
if(Eigen3_VERSION VERSION_LESS 3.4)
  message(FATAL_ERROR "dipole needs Eigen 3.4 or newer; found ${Eigen3_VERSION}")
endif()

include(GNUInstallDirs)

add_library(dipole INTERFACE)
add_library(dipole::dipole ALIAS dipole)
target_compile_features(dipole INTERFACE cxx_std_17)
target_link_libraries(dipole INTERFACE Eigen3::Eigen)
target_include_directories(dipole INTERFACE
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")

# WMMHR2025 (degree 133) as a built-in set, dipole::wmmhr2025 (dipole/wmmhr2025.hpp) and the
# apps' --model wmmhr. On for the top-level build (docs/style.md, point 1): the apps then offer
# the model the U.S./U.K. defence standard recommends with no file to find; off for a project
# that adds this one as a guest (the Python module among them), which pays for it only if it asks. Its table is 17955 rows (812 KB of generated source,
# 575 KB of long double values in a program that uses it); off leaves it out of the sources
# (a program can still read data/WMMHR2025.COF at run time, --model-file). The header is
# generated from data/WMMHR2025.COF at configure time into this build's tree (too large to keep
# in the sources) by cmake/dipoleGenWmmhrHeader.cmake, as scripts/gen_wmm_header.cmake makes
# WMM2025's.
option(DIPOLE_WMMHR "Build WMMHR2025 (degree 133) in as the named set wmmhr" ${PROJECT_IS_TOP_LEVEL})
if(DIPOLE_WMMHR)
  set(_dipole_generated "${PROJECT_BINARY_DIR}/generated/include")
  file(MAKE_DIRECTORY "${_dipole_generated}/dipole/detail")
  execute_process(
    COMMAND "${CMAKE_COMMAND}" "-DIN=${CMAKE_CURRENT_SOURCE_DIR}/data/WMMHR2025.COF"
            "-DOUT=${_dipole_generated}/dipole/detail/wmmhr2025_coefficients.hpp"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/dipoleGenWmmhrHeader.cmake"
    RESULT_VARIABLE _dipole_wmmhr_rc)
  if(NOT _dipole_wmmhr_rc EQUAL 0)
    message(FATAL_ERROR "generating the WMMHR2025 header failed (DIPOLE_WMMHR=OFF leaves it out)")
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
               "${CMAKE_CURRENT_SOURCE_DIR}/data/WMMHR2025.COF"
               "${CMAKE_CURRENT_SOURCE_DIR}/cmake/dipoleGenWmmhrHeader.cmake"
               "${CMAKE_CURRENT_SOURCE_DIR}/cmake/dipoleCofTable.cmake")
  target_include_directories(dipole INTERFACE "$<BUILD_INTERFACE:${_dipole_generated}>")
  target_compile_definitions(dipole INTERFACE DIPOLE_HAS_WMMHR2025=1)
endif()

# The formats (readers, writers, the flag parser): a target of its own, above the physics.
add_subdirectory(io)

if(DIPOLE_INSTALL)
  include(dipoleInstall)
endif()

if(DIPOLE_BUILD_APPS OR DIPOLE_BUILD_TESTS OR DIPOLE_BUILD_FUZZ)
  include(dipoleWarnings)
  dipole_set_warnings(dipole_io)  # io/src: our own sources, under our warnings
  # The calibration's instances, compiled once for the apps and examples that call them.
  include(dipolePrecompiled)
endif()
if(DIPOLE_BUILD_APPS)
  dipole_add_precompiled(dipole_precompiled)
endif()

if(DIPOLE_BUILD_APPS)
  add_subdirectory(apps)
  add_subdirectory(examples)
endif()

if(DIPOLE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# The MEX files for MATLAB and Octave (matlab/), where mkoctfile or MATLAB is found, and their
# Octave tests. Off in the sanitize presets: mkoctfile's build is not sanitized.
option(DIPOLE_BUILD_MEX "Build the MATLAB/Octave MEX files when mkoctfile or MATLAB is found"
       ${PROJECT_IS_TOP_LEVEL})
if(DIPOLE_BUILD_APPS OR DIPOLE_BUILD_TESTS)
  add_subdirectory(matlab)
endif()

option(DIPOLE_BUILD_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(DIPOLE_BUILD_FUZZ)
  include(dipoleWarnings)
  add_subdirectory(tests/fuzz)
endif()

option(DIPOLE_BUILD_BENCH "Build the benchmark programs (Google Benchmark)" OFF)
if(DIPOLE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
