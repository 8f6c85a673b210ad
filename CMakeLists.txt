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

# The formats (readers, writers, the flag parser): a target of its own, above the physics.
add_subdirectory(io)

if(DIPOLE_INSTALL)
  include(dipoleInstall)
endif()

if(DIPOLE_BUILD_APPS OR DIPOLE_BUILD_TESTS)
  include(dipoleWarnings)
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
