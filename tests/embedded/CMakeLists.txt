# The embedded proof (scripts/embedded drives it). Configured two ways:
#  - with cmake/arm-none-eabi-cortex-m4f.cmake: the bare-metal images for QEMU's mps2-an386,
#    one per part (for their sizes) and all parts together, plus the instruction-count image;
#  - with the host's compiler: `embedded_compare`, which recomputes every case in double and
#    checks the target's printed results against the library's stated float bounds.
cmake_minimum_required(VERSION 3.21)
project(dipole_embedded CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

get_filename_component(DIPOLE_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
list(APPEND CMAKE_MODULE_PATH "${DIPOLE_ROOT}/cmake")
include(dipoleWarnings)
# Eigen is header-only: the host's headers serve the cross build too.
set(DIPOLE_EIGEN_INCLUDE_DIR "/usr/include/eigen3" CACHE PATH "Eigen 3.4 headers")

if(CMAKE_CROSSCOMPILING)
  # The issue's two levels: MinSizeRel is -Os, Release is -O2 here (CMake's default is -O3).
  set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
  # part name -> DIPOLE_EMBEDDED_PARTS mask (main.cpp)
  set(_parts none 0 dipole 1 igrf 2 sgp4 4 igrf_flight 8 magnetometer 16 wmm 32 gradient 64
             all 127)
  set(_images)
  while(_parts)
    list(POP_FRONT _parts _name _mask)
    foreach(_count 0 1)
      set(_target "embedded_${_name}")
      if(_count)
        if(NOT _name STREQUAL "all")
          continue()
        endif()
        set(_target "embedded_count")
      endif()
      add_executable(${_target} main.cpp startup.cpp)
      target_include_directories(${_target} PRIVATE "${DIPOLE_ROOT}/include")
      target_include_directories(${_target} SYSTEM PRIVATE "${DIPOLE_EIGEN_INCLUDE_DIR}")
      target_compile_definitions(${_target} PRIVATE DIPOLE_EMBEDDED_PARTS=${_mask}
                                 DIPOLE_EMBEDDED_COUNT=${_count} NDEBUG EIGEN_NO_DEBUG
                                 EIGEN_NO_IO)
      target_compile_options(${_target} PRIVATE -fstack-usage -fcallgraph-info=su)
      target_link_options(${_target} PRIVATE "-T${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld"
                          "-Wl,-Map=$<TARGET_FILE:${_target}>.map")
      dipole_set_warnings(${_target})
    endforeach()
  endwhile()
else()
  add_executable(embedded_compare compare.cpp)
  target_include_directories(embedded_compare PRIVATE "${DIPOLE_ROOT}/include" "${DIPOLE_ROOT}/tests")
  target_include_directories(embedded_compare SYSTEM PRIVATE "${DIPOLE_EIGEN_INCLUDE_DIR}")
  dipole_set_warnings(embedded_compare)
  # The measurement behind compare.cpp's float gradient bound (not run by scripts/embedded).
  add_executable(embedded_gradient_rounding gradient_rounding.cpp)
  target_include_directories(embedded_gradient_rounding PRIVATE "${DIPOLE_ROOT}/include")
  target_include_directories(embedded_gradient_rounding SYSTEM PRIVATE "${DIPOLE_EIGEN_INCLUDE_DIR}")
  dipole_set_warnings(embedded_gradient_rounding)
endif()
