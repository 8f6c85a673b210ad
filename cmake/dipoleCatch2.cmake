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

# A spec that matches no test case must fail, or a test case whose name the discovery splits
# (a ';') or mangles becomes ctest entries that pass without running anything.
#   v2: -w NoTests (exit 2 when a spec matches nothing; Catch2 v2 docs/command-line.md, Warnings).
#   v3: --warn UnmatchedTestSpec (v3 docs/command-line.md, Warnings; a run of no test at all
#       already fails by default in v3, see --allow-running-no-tests).
if(Catch2_VERSION VERSION_GREATER_EQUAL 3)
  set(DIPOLE_CATCH_STRICT_ARGS --warn UnmatchedTestSpec)
  set(DIPOLE_CATCH2_MAJOR 3)
else()
  set(DIPOLE_CATCH_STRICT_ARGS -w NoTests)
  set(DIPOLE_CATCH2_MAJOR 2)
endif()

# dipole_add_catch_test(name src...): a Catch2 test executable, registered test by test.
# Every such executable is also recorded (global property DIPOLE_CATCH_TEST_TARGETS) for the
# check that ctest holds exactly one entry per Catch2 test case.
set(DIPOLE_TEST_RNG_SEED 20260101 CACHE STRING "Fixed Catch2 --rng-seed for reproducible tests")
function(dipole_add_catch_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE dipole::dipole dipole_catch_main dipole_test_support)
  dipole_set_warnings(${name})
  catch_discover_tests(${name}
    TEST_PREFIX "${name}:"
    EXTRA_ARGS --rng-seed ${DIPOLE_TEST_RNG_SEED} ${DIPOLE_CATCH_STRICT_ARGS}
    PROPERTIES LABELS unit)
  set_property(GLOBAL APPEND PROPERTY DIPOLE_CATCH_TEST_TARGETS ${name})
endfunction()

# dipole_catch_discovery_check(): registers the ctest `catch_discovery_matches_test_cases`, which
# compares, for every executable made by dipole_add_catch_test, the ctest entries it was
# registered as with the test cases Catch2 lists (names and count), and rejects names that
# catch_discover_tests cannot pass through intact. Call it once, after the last test target.
function(dipole_catch_discovery_check)
  get_property(_targets GLOBAL PROPERTY DIPOLE_CATCH_TEST_TARGETS)
  set(_lines "")
  foreach(_t IN LISTS _targets)
    string(APPEND _lines "${_t}=$<TARGET_FILE:${_t}>\n")
  endforeach()
  set(_manifest "${CMAKE_CURRENT_BINARY_DIR}/catch_test_executables.txt")
  file(GENERATE OUTPUT "${_manifest}" CONTENT "${_lines}")
  add_test(NAME catch_discovery_matches_test_cases
    COMMAND "${CMAKE_COMMAND}" "-DMANIFEST=${_manifest}" "-DCTEST=${CMAKE_CTEST_COMMAND}"
            "-DBUILD_DIR=${CMAKE_BINARY_DIR}" "-DCATCH2_MAJOR=${DIPOLE_CATCH2_MAJOR}"
            -P "${PROJECT_SOURCE_DIR}/tests/catch_discovery_check.cmake")
  set_tests_properties(catch_discovery_matches_test_cases PROPERTIES LABELS gate)
  # And the strict arguments work with this Catch2: a spec that matches nothing fails.
  list(GET _targets 0 _first)
  add_test(NAME catch_unmatched_spec_fails
    COMMAND ${_first} "no test case has this name" ${DIPOLE_CATCH_STRICT_ARGS})
  set_tests_properties(catch_unmatched_spec_fails PROPERTIES WILL_FAIL TRUE LABELS gate)
endfunction()

# dipole_require_test_tool(what found hint): a test that cannot be registered because a tool or
# library is missing must not vanish. With DIPOLE_REQUIRE_ALL_TESTS (scripts/test sets it) the
# configure fails; otherwise a ctest entry `SKIPPED_<what>` fails with the reason, so the suite
# is red until the tool is installed (scripts/deps.sh lists them).
option(DIPOLE_REQUIRE_ALL_TESTS "Fail the configure when a tool a test needs is missing" OFF)
function(dipole_require_test_tool what found hint)
  if(${found})
    return()
  endif()
  set(_msg "SKIPPED: ${what}: ${hint}")
  if(DIPOLE_REQUIRE_ALL_TESTS)
    message(FATAL_ERROR "${_msg} (DIPOLE_REQUIRE_ALL_TESTS is ON)")
  endif()
  message(WARNING "${_msg}: registered as the failing test SKIPPED_${what}")
  add_test(NAME SKIPPED_${what} COMMAND "${CMAKE_COMMAND}" -E echo "${_msg}")
  set_tests_properties(SKIPPED_${what} PROPERTIES
    FAIL_REGULAR_EXPRESSION "SKIPPED" LABELS skipped)
endfunction()
