# Catch2 v3 where a user has it, else Debian's v2, from one test source (docs/style.md, point 4).
find_package(Catch2 3 QUIET)
if(NOT Catch2_FOUND)
  find_package(Catch2 2 REQUIRED)
endif()

if(TARGET Catch2::Catch2WithMain)
  add_library(dipole_catch_main INTERFACE)
  target_link_libraries(dipole_catch_main INTERFACE Catch2::Catch2WithMain)
else()
  # Catch2 v2 packages without the WithMain target: one TU that defines main.
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/dipole_catch_main.cpp"
    "#define CATCH_CONFIG_MAIN\n#include <catch2/catch.hpp>\n")
  add_library(dipole_catch_main STATIC "${CMAKE_CURRENT_BINARY_DIR}/dipole_catch_main.cpp")
  target_link_libraries(dipole_catch_main PUBLIC Catch2::Catch2)
endif()

if(Catch2_VERSION VERSION_GREATER_EQUAL 3)
  include(Catch)
else()
  include(Catch OPTIONAL RESULT_VARIABLE _dipole_catch_cmake)
  if(NOT _dipole_catch_cmake)
    include("${Catch2_DIR}/Catch.cmake")
  endif()
endif()

# dipole_add_catch_test(name src...): a Catch2 test executable, registered test by test.
set(DIPOLE_TEST_RNG_SEED 20260101 CACHE STRING "Fixed Catch2 --rng-seed for reproducible tests")
function(dipole_add_catch_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE dipole::dipole dipole_catch_main dipole_test_support)
  dipole_set_warnings(${name})
  catch_discover_tests(${name}
    TEST_PREFIX "${name}:"
    EXTRA_ARGS --rng-seed ${DIPOLE_TEST_RNG_SEED}
    PROPERTIES LABELS unit)
endfunction()
