# Run as the ctest `catch_discovery_matches_test_cases` (cmake/dipoleCatch2.cmake): for every
# registration of dipole_add_catch_test, the ctest entries it made ("<name>:<test case>") must be
# exactly the test cases its executable lists for it (all of them, or those of its sources when
# the executable is an area's), one entry per case; and every test case of every executable must
# belong to exactly one registration. A name that catch_discover_tests splits (a ';') or mangles
# shows up here as a missing and an unexpected entry.
#
# -DMANIFEST=file   lines "<name>|<target>|<executable path>|<test spec, ' '-separated, or empty>"
# -DCTEST=path      the ctest to ask for the registered entries (ctest -N)
# -DBUILD_DIR=dir   the build tree
# -DCATCH2_MAJOR=2|3
cmake_minimum_required(VERSION 3.21)

if(CATCH2_MAJOR EQUAL 3)
  set(list_args --list-tests --verbosity quiet)  # v3: names only, one per line
else()
  set(list_args --list-test-names-only)
endif()

# ';' is CMake's list separator: protect it before any text becomes a list, so that a name with
# a ';' stays one element here (and so differs from the pieces ctest registered).
set(semi "<semicolon>")
function(lines_of text out)
  string(REPLACE ";" "${semi}" text "${text}")
  string(REPLACE "\r" "" text "${text}")
  string(REPLACE "\n" ";" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

execute_process(COMMAND "${CTEST}" -N WORKING_DIRECTORY "${BUILD_DIR}"
  OUTPUT_VARIABLE ctest_out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ctest -N failed (${rc}):\n${ctest_out}")
endif()
lines_of("${ctest_out}" ctest_lines)

# Every entry's command line, to check that each Catch2 entry runs with the strict argument
# (cmake/dipoleCatch2.cmake) that makes an unmatched spec fail.
if(CATCH2_MAJOR EQUAL 3)
  set(strict_arg UnmatchedTestSpec)
else()
  set(strict_arg NoTests)
endif()
execute_process(COMMAND "${CTEST}" --show-only=json-v1 WORKING_DIRECTORY "${BUILD_DIR}"
  OUTPUT_VARIABLE ctest_json RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ctest --show-only=json-v1 failed (${rc})")
endif()
string(REPLACE ";" "${semi}" ctest_json "${ctest_json}")
string(JSON n_tests LENGTH "${ctest_json}" tests)
set(lenient "")
if(n_tests GREATER 0)
  math(EXPR last "${n_tests} - 1")
  foreach(i RANGE ${last})
    string(JSON name GET "${ctest_json}" tests ${i} name)
    string(JSON command ERROR_VARIABLE no_command GET "${ctest_json}" tests ${i} command)
    if(no_command OR NOT name MATCHES "^[A-Za-z0-9_]+:")
      continue()  # not a Catch2 entry (those are named <executable>:<test case>)
    endif()
    if(NOT command MATCHES "\"${strict_arg}\"")
      list(APPEND lenient "${name}")
    endif()
  endforeach()
endif()
set(registered "")
foreach(line IN LISTS ctest_lines)
  if(line MATCHES "^ *Test +#[0-9]+: (.*)$")
    list(APPEND registered "${CMAKE_MATCH_1}")
  endif()
endforeach()

file(STRINGS "${MANIFEST}" manifest)
set(failures 0)
set(total_cases 0)
set(total_entries 0)
set(exes "")
foreach(entry IN LISTS manifest)
  string(REPLACE "|" ";" fields "${entry}")
  list(GET fields 0 target)  # the registration's name, the entries' prefix
  list(GET fields 1 exe_target)
  list(GET fields 2 exe)
  list(LENGTH fields n_fields)
  set(spec "")
  if(n_fields GREATER 3)
    list(GET fields 3 spec)
    separate_arguments(spec UNIX_COMMAND "${spec}")
  endif()
  if(NOT exe_target IN_LIST exes)
    list(APPEND exes "${exe_target}")
    set(exe_of_${exe_target} "${exe}")
    set(claimed_${exe_target} 0)
  endif()
  execute_process(COMMAND "${exe}" ${spec} ${list_args} OUTPUT_VARIABLE listed RESULT_VARIABLE rc)
  if(rc LESS 0 OR NOT rc MATCHES "^[0-9]+$")
    message(SEND_ERROR "${target}: listing its test cases failed (${rc})")
    math(EXPR failures "${failures} + 1")
    continue()
  endif()
  lines_of("${listed}" listed_lines)
  set(cases "")
  foreach(name IN LISTS listed_lines)
    if(name STREQUAL "" OR name MATCHES "^[0-9]+ (matching )?test cases?")
      continue()  # v2 ends the bare listing with nothing else; skip any summary line
    endif()
    # Names catch_discover_tests or Catch2's test spec cannot carry through intact.
    if(name MATCHES "${semi}")
      message(SEND_ERROR "${target}: test case name with ';' (ctest splits it): ${name}")
      math(EXPR failures "${failures} + 1")
    endif()
    if(name MATCHES "^[-\"#~]" OR name MATCHES "^exclude:" OR name MATCHES "\\\\"
       OR name MATCHES "^\\*" OR name MATCHES "\\*$" OR name MATCHES "^ " OR name MATCHES " $")
      message(SEND_ERROR "${target}: test case name a test spec misreads "
        "(leading - \" # ~ * exclude: or space, trailing * or space, or a backslash): ${name}")
      math(EXPR failures "${failures} + 1")
    endif()
    list(APPEND cases "${target}:${name}")
  endforeach()
  set(entries "")
  foreach(name IN LISTS registered)
    string(FIND "${name}" "${target}:" at)
    if(at EQUAL 0)
      list(APPEND entries "${name}")
    endif()
  endforeach()
  list(LENGTH cases n_cases)
  list(LENGTH entries n_entries)
  math(EXPR claimed_${exe_target} "${claimed_${exe_target}} + ${n_cases}")
  math(EXPR total_cases "${total_cases} + ${n_cases}")
  math(EXPR total_entries "${total_entries} + ${n_entries}")
  if(n_cases EQUAL 0)
    message(SEND_ERROR "${target}: lists no test case")
    math(EXPR failures "${failures} + 1")
  endif()
  set(missing ${cases})
  list(REMOVE_ITEM missing ${entries})
  set(extra ${entries})
  list(REMOVE_ITEM extra ${cases})
  if(NOT n_cases EQUAL n_entries OR missing OR extra)
    list(JOIN missing "\n    " missing_text)
    list(JOIN extra "\n    " extra_text)
    message(SEND_ERROR "${target}: ${n_cases} Catch2 test cases but ${n_entries} ctest entries\n"
      "  cases without their entry:\n    ${missing_text}\n"
      "  entries that are no test case:\n    ${extra_text}")
    math(EXPR failures "${failures} + 1")
  endif()
endforeach()
# Every test case of an executable is some registration's: a source added to an area's
# executable without its registration would otherwise run nowhere.
foreach(exe_target IN LISTS exes)
  execute_process(COMMAND "${exe_of_${exe_target}}" ${list_args} OUTPUT_VARIABLE listed
    RESULT_VARIABLE rc)
  lines_of("${listed}" listed_lines)
  set(n_all 0)
  foreach(name IN LISTS listed_lines)
    if(NOT name STREQUAL "" AND NOT name MATCHES "^[0-9]+ (matching )?test cases?")
      math(EXPR n_all "${n_all} + 1")
    endif()
  endforeach()
  if(NOT n_all EQUAL claimed_${exe_target})
    message(SEND_ERROR "${exe_target}: ${n_all} Catch2 test cases, but its registrations "
      "claim ${claimed_${exe_target}} (a source of the program without its registration, or "
      "one registered twice)")
    math(EXPR failures "${failures} + 1")
  endif()
endforeach()
list(LENGTH lenient n_lenient)
if(n_lenient GREATER 0)
  list(JOIN lenient "\n    " lenient_text)
  message(SEND_ERROR "${n_lenient} Catch2 entries run without ${strict_arg} (an unmatched spec "
    "would pass):\n    ${lenient_text}")
  math(EXPR failures "${failures} + 1")
endif()
list(LENGTH manifest n_registrations)
list(LENGTH exes n_exes)
message(STATUS "${n_exes} Catch2 executables, ${n_registrations} registrations: "
  "${total_cases} test cases, ${total_entries} ctest entries")
if(failures GREATER 0)
  message(FATAL_ERROR "${failures} discovery problem(s)")
endif()
