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

# Shared precompiled header for the Catch2 test programs (the suite's build time, issue 32):
# Eigen, Catch2 and the umbrella header are parsed once per build instead of once per test
# source. Every dipole_add_catch_test executable reuses it (REUSE_FROM dipole_test_pch); GCC
# and Clang check that a program's flags match the header's and otherwise include the headers
# as text, so a program built with other flags (-UNDEBUG) is only slower, never different.
# EIGEN_RUNTIME_NO_MALLOC is on for every test source (dipole_test_support), so that the
# header's Eigen has the malloc guard that tests/support/counting_new.hpp relies on.
option(DIPOLE_TEST_PCH "Precompile Eigen, Catch2 and dipole/dipole.hpp for the tests" ON)
function(_dipole_test_pch_target)
  if(TARGET dipole_test_pch OR NOT DIPOLE_TEST_PCH)
    return()
  endif()
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/dipole_test_pch.cpp"
    "// The translation unit that builds the tests' precompiled header.\n")
  add_library(dipole_test_pch OBJECT "${CMAKE_CURRENT_BINARY_DIR}/dipole_test_pch.cpp")
  target_link_libraries(dipole_test_pch PRIVATE dipole::dipole dipole_catch_main
                                                dipole_test_support)
  dipole_set_warnings(dipole_test_pch)
  target_precompile_headers(dipole_test_pch PRIVATE <Eigen/Core> <Eigen/Geometry>
    "${PROJECT_SOURCE_DIR}/tests/support/catch.hpp" "${PROJECT_SOURCE_DIR}/include/dipole/dipole.hpp")
endfunction()

# Each candidate program reuses the header unless its own options change what the header was
# built with (-UNDEBUG, -D, -m..., -O..., -std=, -fno-exceptions, -fno-rtti): GCC would then
# refuse the header, and -Winvalid-pch with -Werror makes that an error. Such a program
# includes its headers itself, as with NO_PCH.
function(_dipole_reuse_test_pch)
  get_property(_targets GLOBAL PROPERTY DIPOLE_CATCH_PCH_CANDIDATES)
  get_target_property(_base dipole_test_pch COMPILE_OPTIONS)
  foreach(_t IN LISTS _targets)
    get_target_property(_opts ${_t} COMPILE_OPTIONS)
    set(_reuse TRUE)
    foreach(_o IN LISTS _opts)
      if(NOT _o IN_LIST _base AND
         _o MATCHES "^-(U|D|m|O|std=|fno-exceptions|fno-rtti|fexceptions|frtti)")
        set(_reuse FALSE)
      endif()
    endforeach()
    if(_reuse)
      target_precompile_headers(${_t} REUSE_FROM dipole_test_pch)
    endif()
  endforeach()
endfunction()

# The area programs are unity builds (docs/test-time.md, "Unity builds of the area programs"):
# CMake compiles their sources DIPOLE_TEST_UNITY_BATCH_SIZE at a time as one translation unit
# each, in the order they are added, so that the inline functions and template instances
# (Eigen, Catch2, the library's) the sources share are compiled once per batch instead of once
# per source. The sources' file-local names are therefore distinct within an area (a name
# several files need is in tests/support/, taken with a using-declaration; test_tools' sources
# each keep theirs in a namespace named after the file). CMake leaves out on its own a source
# with compile definitions or options of its own; SKIP_UNITY_BUILD_INCLUSION keeps out another.
option(DIPOLE_TEST_UNITY_BUILD "Build each area's test sources in batches (unity build)" ON)
set(DIPOLE_TEST_UNITY_BATCH_SIZE 8 CACHE STRING
  "Test sources per translation unit of an area program (0: the whole area in one)")

# dipole_add_catch_test(name src... [AREA area] [NO_PCH]): Catch2 test sources, registered test
# case by test case as the ctest entries "name:<test case>".
#   Without AREA: an executable `name` of its own, built from src.
#   With AREA: src joins the executable `area` (one program per area of the library, created by
#   its first call; the program's flags are the area's), and `name:` registers only the test
#   cases written in src (Catch2's filename tags, -#), so the entries keep their names.
#   NO_PCH: no precompiled header (a program whose options would change it, e.g. -UNDEBUG,
#   goes without it anyway; see _dipole_reuse_test_pch).
# Every registration is recorded (global property DIPOLE_CATCH_REGISTRATIONS) for the check
# that ctest holds exactly one entry per Catch2 test case.
set(DIPOLE_TEST_RNG_SEED 20260101 CACHE STRING "Fixed Catch2 --rng-seed for reproducible tests")
function(dipole_add_catch_test name)
  cmake_parse_arguments(PARSE_ARGV 1 _arg "NO_PCH" "AREA" "")
  set(_sources ${_arg_UNPARSED_ARGUMENTS})
  if(_arg_AREA)
    set(_exe ${_arg_AREA})
    set(_spec "-#")  # Catch2: every test case tagged with its file name, [#stem]
    set(_tags "")
    foreach(_src IN LISTS _sources)
      get_filename_component(_stem "${_src}" NAME_WE)
      list(APPEND _tags "[#${_stem}]")
    endforeach()
    list(JOIN _tags "," _tags)
    list(APPEND _spec "${_tags}")
  else()
    set(_exe ${name})
    set(_spec "")
  endif()
  if(NOT TARGET ${_exe})
    add_executable(${_exe} ${_sources})
    target_link_libraries(${_exe} PRIVATE dipole::dipole dipole_catch_main dipole_test_support)
    dipole_set_warnings(${_exe})
    _dipole_test_pch_target()
    if(DIPOLE_TEST_PCH AND NOT _arg_NO_PCH)
      # Decided at the end of the directory, once the program's own options are all set.
      set_property(GLOBAL APPEND PROPERTY DIPOLE_CATCH_PCH_CANDIDATES ${_exe})
      get_property(_deferred GLOBAL PROPERTY DIPOLE_CATCH_PCH_DEFERRED)
      if(NOT _deferred)
        set_property(GLOBAL PROPERTY DIPOLE_CATCH_PCH_DEFERRED TRUE)
        cmake_language(DEFER CALL _dipole_reuse_test_pch)
      endif()
    endif()
    set_property(GLOBAL APPEND PROPERTY DIPOLE_CATCH_TEST_TARGETS ${_exe})
    if(_arg_AREA AND DIPOLE_TEST_UNITY_BUILD)
      set_target_properties(${_exe} PROPERTIES UNITY_BUILD ON
        UNITY_BUILD_BATCH_SIZE ${DIPOLE_TEST_UNITY_BATCH_SIZE})
    endif()
  else()
    target_sources(${_exe} PRIVATE ${_sources})
  endif()
  catch_discover_tests(${_exe}
    TEST_PREFIX "${name}:"
    TEST_SPEC ${_spec}
    EXTRA_ARGS --rng-seed ${DIPOLE_TEST_RNG_SEED} ${DIPOLE_CATCH_STRICT_ARGS}
    PROPERTIES LABELS unit)
  list(JOIN _spec " " _spec_text)
  set_property(GLOBAL APPEND PROPERTY DIPOLE_CATCH_REGISTRATIONS "${name}|${_exe}|${_spec_text}")
endfunction()

# dipole_catch_discovery_check(): registers the ctest `catch_discovery_matches_test_cases`, which
# compares, for every registration made by dipole_add_catch_test, the ctest entries it made with
# the test cases Catch2 lists for it (names and count), checks that every test case of every
# program belongs to exactly one registration, and rejects names that catch_discover_tests
# cannot pass through intact. Call it once, after the last test target.
function(dipole_catch_discovery_check)
  get_property(_registrations GLOBAL PROPERTY DIPOLE_CATCH_REGISTRATIONS)
  get_property(_targets GLOBAL PROPERTY DIPOLE_CATCH_TEST_TARGETS)
  set(_lines "")
  foreach(_r IN LISTS _registrations)
    string(REPLACE "|" ";" _fields "${_r}")
    list(GET _fields 0 _name)
    list(GET _fields 1 _t)
    list(LENGTH _fields _n)
    set(_spec "")
    if(_n GREATER 2)
      list(GET _fields 2 _spec)
    endif()
    string(APPEND _lines "${_name}|${_t}|$<TARGET_FILE:${_t}>|${_spec}\n")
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
