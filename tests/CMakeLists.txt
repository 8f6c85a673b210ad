include(dipoleCatch2)

add_library(dipole_test_support INTERFACE)
target_include_directories(dipole_test_support INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(dipole_test_support INTERFACE
  DIPOLE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  # The same Eigen in every test source, the precompiled one included: with the malloc guard
  # (live only where NDEBUG is off, i.e. in the no-allocation tests; support/counting_new.hpp).
  EIGEN_RUNTIME_NO_MALLOC)
# -pthread for every test source alike (the io tests need it), so that they share one
# precompiled header (cmake/dipoleCatch2.cmake).
find_package(Threads REQUIRED)
target_link_libraries(dipole_test_support INTERFACE Threads::Threads)
# The calibration's instances compiled once for the test programs, with their Eigen.
dipole_add_precompiled(dipole_precompiled_tests DEFINITIONS EIGEN_RUNTIME_NO_MALLOC)
target_link_libraries(dipole_test_support INTERFACE dipole_precompiled_tests)

# The test programs are one per area (dipole_add_catch_test's AREA), each file's test cases
# registered under its own name ("test_frames:<case>"): fewer links, and one precompiled
# header for all (docs/test-time.md). A file that needs flags of its own has a program of its
# own: the no-allocation tests (-UNDEBUG, and each defines the global operator new), and the
# bit-for-bit AutoDiff and series tests (-ffp-contract=off, an area of their own). Each area
# program is a unity build (cmake/dipoleCatch2.cmake): its sources' file-local names are
# distinct (docs/test-time.md, "Adding a test file").

# The tilted dipole, its frames, rates and batch path (area test_core).
foreach(_t test_reference test_unit_norm test_vector_check test_identities test_params
           test_autodiff)
  dipole_add_catch_test(${_t} ${_t}.cpp AREA test_core)
endforeach()
dipole_add_catch_test(test_scalar_types test_scalar_types.cpp test_scalar_types_b.cpp
  AREA test_core)
# The second translation units of test_scalar_types and test_magnetometer (a missing `inline`
# in a header fails the link only across two of them) stay out of the area's unity build.
set_source_files_properties(test_scalar_types_b.cpp test_magnetometer_b.cpp PROPERTIES
  SKIP_UNITY_BUILD_INCLUSION ON)

# Flight-software rules (docs/style.md, point 10): core headers built without exceptions, RTTI or
# iostream, run as a test named `name` (its source includes compile_only/flight_rules_check.hpp).
function(dipole_add_flight_rules_test name source)
  add_executable(test_${name} ${source})
  target_link_libraries(test_${name} PRIVATE dipole::dipole)
  target_compile_definitions(test_${name} PRIVATE EIGEN_NO_IO)
  target_compile_options(test_${name} PRIVATE -fno-exceptions -fno-rtti)
  dipole_set_warnings(test_${name})
  add_test(NAME ${name} COMMAND test_${name})
endfunction()

# Every core header under flight-software rules.
dipole_add_flight_rules_test(flight_rules compile_only/flight_rules.cpp)

# Must-not-compile: an integer scalar stops at the static_assert with its message.
add_test(NAME compile_fail_integer_scalar
  COMMAND "${CMAKE_COMMAND}" --build "${CMAKE_BINARY_DIR}" --target dipole_compile_fail_integer
          --config $<CONFIG>)
# Label `source`: a static_assert's message, whatever the build's flags (the sanitize preset
# leaves it to the release run).
set_tests_properties(compile_fail_integer_scalar PROPERTIES
  PASS_REGULAR_EXPRESSION "the scalar type must be float, double, long double" LABELS source)
add_executable(dipole_compile_fail_integer EXCLUDE_FROM_ALL compile_fail/integer_scalar.cpp)
target_link_libraries(dipole_compile_fail_integer PRIVATE dipole::dipole)

# The apps, tested as tools.
# One program for all of them (area test_tools), which knows every app's path.
if(TARGET dipole-csv AND TARGET dipole-field AND TARGET bdot_example AND TARGET dipole-track
   AND TARGET dipole-calibrate)
  set(_dipole_have_apps TRUE)
else()
  set(_dipole_have_apps FALSE)
endif()
if(_dipole_have_apps)
  dipole_add_catch_test(test_cli test_cli.cpp AREA test_tools)
  target_compile_definitions(test_tools PRIVATE
    DIPOLE_CSV_PATH="$<TARGET_FILE:dipole-csv>" DIPOLE_FIELD_EXE="$<TARGET_FILE:dipole-field>"
    DIPOLE_BDOT_PATH="$<TARGET_FILE:bdot_example>" DIPOLE_TRACK_EXE="$<TARGET_FILE:dipole-track>"
    DIPOLE_README_PATH="${PROJECT_SOURCE_DIR}/README.md"
    DIPOLE_CLI_DOC_PATH="${PROJECT_SOURCE_DIR}/docs/cli.md"
    DIPOLE_WMM_TABLE="${PROJECT_SOURCE_DIR}/data/WMM2025.COF")
  target_link_libraries(test_tools PRIVATE dipole::io)
  add_dependencies(test_tools dipole-csv dipole-field bdot_example dipole-track dipole-calibrate)
  # Every flag's effect, the --compare report's every column, and the 50-digit references at
  # general phases through the flags, each against values computed in the test (no apps/ code).
  # --model-file (a coefficient file read at run time) in the apps.
  dipole_add_catch_test(test_model_file_app test_model_file_app.cpp AREA test_tools)
  dipole_add_catch_test(test_model_file_tools test_model_file_tools.cpp AREA test_tools)
  target_compile_definitions(test_tools PRIVATE DIPOLE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  foreach(_t test_cli_flags test_compare_columns test_general_reference)
    dipole_add_catch_test(${_t} ${_t}.cpp AREA test_tools)
  endforeach()
endif()

# The .npy writer (dipole/io/npy_writer.hpp), and dipole-csv --format npy read back by numpy against
# the CSV. numpy is a test-only dependency (Debian: python3-numpy): the first python3 that
# imports it, /usr/bin's before the PATH's.
set(DIPOLE_NUMPY_PYTHON "" CACHE FILEPATH "A python3 with numpy, for the .npy tests")
if(NOT DIPOLE_NUMPY_PYTHON)
  find_program(_dipole_py_path python3)
  foreach(_py /usr/bin/python3 ${_dipole_py_path})
    if(EXISTS "${_py}" AND NOT DIPOLE_NUMPY_PYTHON)
      execute_process(COMMAND "${_py}" -c "import numpy" RESULT_VARIABLE _rc OUTPUT_QUIET
                      ERROR_QUIET)
      if(_rc EQUAL 0)
        set(DIPOLE_NUMPY_PYTHON "${_py}" CACHE FILEPATH "A python3 with numpy" FORCE)
      endif()
    endif()
  endforeach()
endif()
# The output's writeback started as it is written (dipole/io/write_behind.hpp), under the row stream.
# The io layer's pieces are one program (area test_io).
dipole_add_catch_test(test_write_behind test_write_behind.cpp AREA test_io)
target_link_libraries(test_io PRIVATE dipole::io)
# The shortest-decimal formatter's pieces (dipole/io/shortest_double.hpp), and its generated table.
dipole_add_catch_test(test_shortest_digits test_shortest_digits.cpp AREA test_io)
find_program(DIPOLE_PYTHON3 python3)
if(DIPOLE_PYTHON3)
  add_test(NAME shortest_table_is_current
    COMMAND "${DIPOLE_PYTHON3}" "${PROJECT_SOURCE_DIR}/scripts/gen_shortest_table.py"
            --check "${PROJECT_SOURCE_DIR}/io/include/dipole/io/shortest_double_table.hpp")
  set_tests_properties(shortest_table_is_current PROPERTIES LABELS "tool;source")
endif()
dipole_require_test_tool(python3 DIPOLE_PYTHON3
  "python3 not found (Debian: python3): io/include/dipole/io/shortest_double_table.hpp is not checked against its generator (shortest_table_is_current)")
# Worker threads that start on a CPU of their own (dipole/io/worker_threads.hpp).
dipole_add_catch_test(test_worker_threads test_worker_threads.cpp AREA test_io)
dipole_add_catch_test(test_npy_writer test_npy_writer.cpp AREA test_io)
# The CSV's number formatter (dipole/io/shortest_double.hpp) against std::to_chars, byte for byte.
dipole_add_catch_test(test_shortest_double test_shortest_double.cpp AREA test_io)
# GP element sets from OMM KVN and CelesTrak CSV (dipole/io/gp_reader.hpp) against python-sgp4.
# The whole-file read in front of the GP, EOP, leap-second and coefficient readers.
dipole_add_catch_test(test_text_file test_text_file.cpp AREA test_io)
dipole_add_catch_test(test_gp_reader test_gp_reader.cpp AREA test_io)
# The same from OMM XML and CelesTrak's and Space-Track's JSON (omm_xml.hpp, gp_json.hpp).
dipole_add_catch_test(test_gp_formats test_gp_formats.cpp AREA test_io)

# The Earth-orientation readers (io/include/dipole/io/eop_reader.hpp) against astropy's values.
dipole_add_catch_test(test_eop_reader test_eop_reader.cpp AREA test_io)
# The leap-second readers (leap_second_reader.hpp, sha1.hpp): IERS and IETF files.
dipole_add_catch_test(test_leap_second_reader test_leap_second_reader.cpp AREA test_io)
# The typed requests of the apps (dipole/io/csv_request.hpp, field_request.hpp) and their names.
dipole_add_catch_test(test_requests test_requests.cpp AREA test_io)
if(DIPOLE_NUMPY_PYTHON)
  # On the whole program (only test_npy_writer.cpp uses it), so that the source stays in the
  # unity build (cmake/dipoleCatch2.cmake).
  target_compile_definitions(test_io PRIVATE DIPOLE_NUMPY_PYTHON="${DIPOLE_NUMPY_PYTHON}")
  if(TARGET dipole-csv)
    add_test(NAME cli_npy_against_csv
      COMMAND "${DIPOLE_NUMPY_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/npy_against_csv.py"
              "$<TARGET_FILE:dipole-csv>")
    set_tests_properties(cli_npy_against_csv PROPERTIES LABELS tool)
  endif()
  if(TARGET dipole-track)
    add_test(NAME track_npy_against_csv
      COMMAND "${DIPOLE_NUMPY_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/track_npy_against_csv.py"
              "$<TARGET_FILE:dipole-track>")
    set_tests_properties(track_npy_against_csv PROPERTIES LABELS tool)
  endif()
endif()
if(DIPOLE_NUMPY_PYTHON)
  set(_dipole_have_numpy TRUE)
else()
  set(_dipole_have_numpy FALSE)
endif()
dipole_require_test_tool(numpy _dipole_have_numpy
  "no python3 with numpy (Debian: python3-numpy): the .npy files are not read back by numpy (cli_npy_against_csv, track_npy_against_csv, and that part of test_npy_writer)")

# Package consumers: find_package after cmake --install, and add_subdirectory.
foreach(_mode find_package add_subdirectory)
  add_test(NAME consumer_${_mode}
    COMMAND "${CMAKE_COMMAND}" -DMODE=${_mode} "-DDIPOLE_BINARY_DIR=${PROJECT_BINARY_DIR}"
            "-DDIPOLE_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
            "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_${_mode}"
            "-DGENERATOR=${CMAKE_GENERATOR}"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake")
  # Label `source`: the result depends on the sources only, not on the build's flags, so the
  # sanitize preset (CMakePresets.json) leaves these to the release run.
  set_tests_properties(consumer_${_mode} PROPERTIES LABELS "package;source")
endforeach()

# No allocation on the hot path: built without NDEBUG so Eigen's malloc guard is live.
dipole_add_catch_test(test_no_alloc test_no_alloc.cpp NO_PCH)
target_compile_options(test_no_alloc PRIVATE -UNDEBUG)

# The plot script draws its seven figures from a short run (gnuplot-nox from scripts/test).
find_program(DIPOLE_GNUPLOT gnuplot)
if(DIPOLE_GNUPLOT AND TARGET dipole-csv)
  add_test(NAME plot_script
    COMMAND bash -c "set -e; d=$(mktemp -d); \"$0\" --samples 2000 --dt 2.7 -o \"$d/f.csv\"; \"$1\" \"$d/f.csv\" \"$d/fig\"; n=$(ls \"$d/fig\" | grep -c -E '[.](png|svg)$'); rm -rf \"$d\"; test \"$n\" -eq 14"
            "$<TARGET_FILE:dipole-csv>" "${PROJECT_SOURCE_DIR}/scripts/plot")
  set_tests_properties(plot_script PROPERTIES LABELS tool)
endif()
dipole_require_test_tool(gnuplot DIPOLE_GNUPLOT
  "gnuplot not found (Debian: gnuplot-nox): plot_script and plot_bdot_script are not registered")

# Progress: shown on a terminal for a run of over a second (script(1) gives it a pty), and
# never otherwise (every other CLI test checks that stderr stays empty).
find_program(DIPOLE_SCRIPT_TOOL script)
if(DIPOLE_SCRIPT_TOOL AND TARGET dipole-csv)
  add_test(NAME cli_progress_on_terminal
    COMMAND bash -c "d=$(mktemp -d); out=$(\"$0\" -qec \"'$1' --samples 8000000 -o '$d/f.csv'\" /dev/null); rm -rf \"$d\"; [[ $out == *'% ('*' rows)'* ]]"
            "${DIPOLE_SCRIPT_TOOL}" "$<TARGET_FILE:dipole-csv>")
  set_tests_properties(cli_progress_on_terminal PROPERTIES LABELS tool)
endif()
dipole_require_test_tool(script DIPOLE_SCRIPT_TOOL
  "script(1) not found (Debian: bsdutils): the progress-on-a-terminal test is not registered")

# --- Issue "Any orbit, any frame": vector dipole, frame rotations, rates, B-dot example. ---
foreach(_t test_vector_dipole test_frames test_rates test_frame_rates)
  dipole_add_catch_test(${_t} ${_t}.cpp AREA test_core)
endforeach()
# No allocation in the vector dipole, frames and rates (as test_no_alloc, without NDEBUG).
dipole_add_catch_test(test_no_alloc_vector test_no_alloc_vector.cpp NO_PCH)
target_compile_options(test_no_alloc_vector PRIVATE -UNDEBUG)

# The B-dot example, tested as a tool; and its plot script (when gnuplot is there).
if(TARGET bdot_example)
  # Every flag's effect, against values derived by hand (tests/test_bdot_flags.cpp).
  if(_dipole_have_apps)
    dipole_add_catch_test(test_bdot_flags test_bdot_flags.cpp AREA test_tools)
  endif()
  foreach(_check header detumble magnetometer torque_free bad_args)
    add_test(NAME bdot_example_${_check}
      COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/bdot_example_test.sh"
              "$<TARGET_FILE:bdot_example>" ${_check})
    set_tests_properties(bdot_example_${_check} PROPERTIES LABELS tool)
  endforeach()
  if(DIPOLE_GNUPLOT)
    add_test(NAME plot_bdot_script
      COMMAND bash -c "set -e; d=$(mktemp -d); \"$0\" \"$1\" \"$d/b.png\" -- --orbits 0.5; s=$(stat -c %s \"$d/b.png\"); rm -rf \"$d\"; test \"$s\" -gt 10000"
              "${PROJECT_SOURCE_DIR}/scripts/plot_bdot" "$<TARGET_FILE:bdot_example>")
    set_tests_properties(plot_bdot_script PROPERTIES LABELS tool)
  endif()
endif()

# The attitude loop example, tested as a tool; and its plot script (when gnuplot is there).
if(TARGET attitude_loop_example)
  add_test(NAME attitude_loop_example_converges
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/attitude_loop_example_test.sh"
            "$<TARGET_FILE:attitude_loop_example>")
  set_tests_properties(attitude_loop_example_converges PROPERTIES LABELS tool)
  if(DIPOLE_GNUPLOT)
    add_test(NAME plot_attitude_script
      COMMAND bash -c "set -e; d=$(mktemp -d); \"$0\" \"$1\" \"$d/a.png\"; s=$(stat -c %s \"$d/a.png\"); rm -rf \"$d\"; test \"$s\" -gt 10000"
              "${PROJECT_SOURCE_DIR}/scripts/plot_attitude" "$<TARGET_FILE:attitude_loop_example>")
    set_tests_properties(plot_attitude_script PROPERTIES LABELS tool)
  endif()
endif()

# Batch evaluation (include/dipole/batch.hpp): against the scalar path, and without allocation.
dipole_add_catch_test(test_batch test_batch.cpp AREA test_core)
dipole_add_catch_test(test_batch_noalloc test_batch_noalloc.cpp NO_PCH)
target_compile_options(test_batch_noalloc PRIVATE -UNDEBUG)  # Eigen's malloc guard needs it

# --- IGRF-14: official values, time rule, poles, dipole limit, frames, GeographicLib ----------
set(DIPOLE_IGRF_TABLE "${PROJECT_SOURCE_DIR}/data/igrf14coeffs.txt")
dipole_add_catch_test(test_igrf_official test_igrf_official.cpp AREA test_igrf)
dipole_add_catch_test(test_igrf_time test_igrf_time.cpp AREA test_igrf)
target_compile_definitions(test_igrf PRIVATE DIPOLE_IGRF_TABLE="${DIPOLE_IGRF_TABLE}")
foreach(_t test_igrf_poles test_igrf_dipole test_igrf_frames test_igrf_gradient)
  dipole_add_catch_test(${_t} ${_t}.cpp AREA test_igrf)
endforeach()
# Its AutoDiff values are compared bit for bit with the double path, and the series' one-set and
# two-set sums with each other at epoch instants: the same operations only if no path is
# contracted into FMAs (x86-64 without -march has none; aarch64 contracts). Every source of
# their program is built so, or an inline function's contracted copy could be the one linked.
dipole_add_catch_test(test_igrf_series test_igrf_series.cpp AREA test_igrf_exact)
dipole_add_catch_test(test_igrf_autodiff test_igrf_autodiff.cpp AREA test_igrf_exact)
# The run-time model (dipole/sh_model.hpp): bit for bit against the compiled-in sets, degree 133.
dipole_add_catch_test(test_sh_model test_sh_model.cpp AREA test_igrf_exact)
dipole_add_catch_test(test_sh_model_fast test_sh_model_fast.cpp AREA test_igrf_exact)
target_compile_options(test_igrf_exact PRIVATE -ffp-contract=off)
dipole_add_catch_test(test_igrf_compare test_igrf_compare.cpp AREA test_igrf)
dipole_add_catch_test(test_model_sets test_model_sets.cpp AREA test_igrf)
# WMM2025 through the same synthesis, NOAA's test values, and the magnetic elements.
dipole_add_catch_test(test_wmm2025 test_wmm2025.cpp AREA test_igrf)
dipole_add_catch_test(test_magnetic_elements test_magnetic_elements.cpp AREA test_igrf)
# Coefficient files read at run time (dipole/io/sh_coefficient_file.hpp): IGRF-14's and
# WMM2025's files against the compiled-in sets, WMMHR2025, malformed files.
dipole_add_catch_test(test_sh_coefficient_file test_sh_coefficient_file.cpp AREA test_igrf)
dipole_add_catch_test(test_wmm_pygeomag test_wmm_pygeomag.cpp AREA test_igrf)
target_compile_definitions(test_igrf PRIVATE DIPOLE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_link_libraries(test_igrf PRIVATE dipole::io)
dipole_add_catch_test(test_igrf_scalar test_igrf_scalar.cpp test_igrf_scalar_b.cpp NO_PCH)
# Many points at a time (include/dipole/igrf_batch.hpp) against the one-point synthesis.
dipole_add_catch_test(test_igrf_batch test_igrf_batch.cpp AREA test_igrf)
# The allocation counter needs Eigen's malloc guard live (docs/style.md, point 10), in both TUs.
target_compile_options(test_igrf_scalar PRIVATE -UNDEBUG)
target_compile_definitions(test_igrf_scalar PRIVATE EIGEN_RUNTIME_NO_MALLOC)

# The checked-in generated header must match the release table it was made from.
add_test(NAME igrf14_header_is_current
  COMMAND "${CMAKE_COMMAND}" "-DIN=${DIPOLE_IGRF_TABLE}"
          "-DOUT=${CMAKE_CURRENT_BINARY_DIR}/igrf14_coefficients.hpp"
          "-DCHECK_AGAINST=${PROJECT_SOURCE_DIR}/include/dipole/detail/igrf14_coefficients.hpp"
          -P "${PROJECT_SOURCE_DIR}/scripts/gen_igrf_header.cmake")
set_tests_properties(igrf14_header_is_current PROPERTIES LABELS source)
# The same for WMM2025 (its synthesis arrives with the WMM issue; the table is here already).
add_test(NAME wmm2025_header_is_current
  COMMAND "${CMAKE_COMMAND}" "-DIN=${PROJECT_SOURCE_DIR}/data/WMM2025.COF"
          "-DOUT=${CMAKE_CURRENT_BINARY_DIR}/wmm2025_coefficients.hpp"
          "-DCHECK_AGAINST=${PROJECT_SOURCE_DIR}/include/dipole/detail/wmm2025_coefficients.hpp"
          -P "${PROJECT_SOURCE_DIR}/scripts/gen_wmm_header.cmake")
set_tests_properties(wmm2025_header_is_current PROPERTIES LABELS source)

# Cross-check against GeographicLib's MagneticModel (Debian: libgeographiclib-dev).
find_library(DIPOLE_GEOGRAPHICLIB_LIBRARY NAMES GeographicLib Geographic)
find_path(DIPOLE_GEOGRAPHICLIB_INCLUDE_DIR GeographicLib/MagneticModel.hpp)
if(DIPOLE_GEOGRAPHICLIB_LIBRARY AND DIPOLE_GEOGRAPHICLIB_INCLUDE_DIR)
  # In the area test_igrf, which then links GeographicLib.
  dipole_add_catch_test(test_igrf_geographiclib test_igrf_geographiclib.cpp AREA test_igrf)
  target_include_directories(test_igrf SYSTEM PRIVATE "${DIPOLE_GEOGRAPHICLIB_INCLUDE_DIR}")
  target_link_libraries(test_igrf PRIVATE "${DIPOLE_GEOGRAPHICLIB_LIBRARY}")
  # The secular variation against GeographicLib's time derivative.
  dipole_add_catch_test(test_igrf_sv test_igrf_sv.cpp AREA test_igrf)
  dipole_add_catch_test(test_elements_geographiclib test_elements_geographiclib.cpp
    AREA test_igrf)
  # WMMHR2025 (degree 133) read at run time against GeographicLib's MagneticModel.
  dipole_add_catch_test(test_wmmhr_geographiclib test_wmmhr_geographiclib.cpp AREA test_igrf)
  target_compile_definitions(test_igrf PRIVATE
    DIPOLE_WMM_TABLE="${PROJECT_SOURCE_DIR}/data/WMM2025.COF")
  set(_dipole_have_geographiclib TRUE)
else()
  set(_dipole_have_geographiclib FALSE)
endif()
# dipole-csv --compare with a degree-133 model file (test_compare_columns.cpp) against it too.
if(_dipole_have_apps AND _dipole_have_geographiclib)
  target_compile_definitions(test_tools PRIVATE DIPOLE_TEST_GEOGRAPHICLIB)
  target_include_directories(test_tools SYSTEM PRIVATE "${DIPOLE_GEOGRAPHICLIB_INCLUDE_DIR}")
  target_link_libraries(test_tools PRIVATE "${DIPOLE_GEOGRAPHICLIB_LIBRARY}")
endif()
dipole_require_test_tool(GeographicLib _dipole_have_geographiclib
  "GeographicLib not found (Debian: libgeographiclib-dev): test_igrf_geographiclib is not built")

# The dipole-field app, run as a tool.
if(_dipole_have_apps)
  dipole_add_catch_test(test_dipole_field_app test_dipole_field_app.cpp AREA test_tools)
  dipole_add_catch_test(test_dipole_field_flags test_dipole_field_flags.cpp AREA test_tools)
  # --model wmm, --elements, --compare-model through dipole-field and dipole-csv.
  dipole_add_catch_test(test_wmm_apps test_wmm_apps.cpp AREA test_tools)
  dipole_add_catch_test(test_dipole_field_derivatives test_dipole_field_derivatives.cpp
    AREA test_tools)
endif()

# ---- SGP4/SDP4 and TLE parsing (include/dipole/tle.hpp, include/dipole/sgp4.hpp) ----
# With the time scales and Earth orientation below: the area test_sgp4_time_frames.
foreach(_t test_sgp4_verification test_sgp4_random test_sgp4_batch test_tle)
  dipole_add_catch_test(${_t} ${_t}.cpp AREA test_sgp4_time_frames)
endforeach()
# GP element sets (include/dipole/gp_elements.hpp): from a TLE, SGP4 from them, the refusals,
# the UTC day count across the 2005-12-31 leap second against python-sgp4.
dipole_add_catch_test(test_gp_elements test_gp_elements.cpp AREA test_sgp4_time_frames)
# The Earth-orientation series (include/dipole/eop_series.hpp): interpolation, leap seconds.
dipole_add_catch_test(test_eop_series test_eop_series.cpp AREA test_sgp4_time_frames)
# Errors, statelessness, no allocation (counting operator new: without NDEBUG), float's cost.
dipole_add_catch_test(test_sgp4_properties test_sgp4_properties.cpp NO_PCH)
target_compile_options(test_sgp4_properties PRIVATE -UNDEBUG)
# Flight-software rules for tle.hpp and sgp4.hpp (no exceptions, RTTI or iostream).
dipole_add_flight_rules_test(flight_rules_sgp4 compile_only/flight_rules_sgp4.cpp)
# Must-not-compile: basic_sgp4<float> stops at its static_assert with the reason.
add_test(NAME compile_fail_sgp4_float
  COMMAND "${CMAKE_COMMAND}" --build "${CMAKE_BINARY_DIR}" --target dipole_compile_fail_sgp4_float
          --config $<CONFIG>)
set_tests_properties(compile_fail_sgp4_float PROPERTIES
  PASS_REGULAR_EXPRESSION "dipole::basic_sgp4 is double only" LABELS source)
add_executable(dipole_compile_fail_sgp4_float EXCLUDE_FROM_ALL compile_fail/sgp4_float.cpp)
target_link_libraries(dipole_compile_fail_sgp4_float PRIVATE dipole::dipole)
# ---- end of SGP4/SDP4 and TLE parsing ----

# --- Issue "What the magnetometer reads": attitude, reproducible randomness, the sensor model --
# (area test_sensor; threads come with dipole_test_support)
dipole_add_catch_test(test_random test_random.cpp AREA test_sensor)
dipole_add_catch_test(test_attitude test_attitude.cpp AREA test_sensor)
dipole_add_catch_test(test_earth_shadow test_earth_shadow.cpp AREA test_sensor)
dipole_add_catch_test(test_attitude_from_vectors test_attitude_from_vectors.cpp AREA test_sensor)
dipole_add_catch_test(test_attitude_mekf test_attitude_mekf.cpp AREA test_sensor)
dipole_add_catch_test(test_magnetometer test_magnetometer.cpp test_magnetometer_b.cpp
  AREA test_sensor)
# Issue 30: magnetometer calibration against the model field.
dipole_add_catch_test(test_magnetometer_calibration test_magnetometer_calibration.cpp
  AREA test_sensor)
# TWOSTEP without a noise sigma, double and float, on the attitude loop example's orbit.
dipole_add_catch_test(test_magnetometer_calibration_orbit test_magnetometer_calibration_orbit.cpp
  AREA test_sensor)
# No allocation in the attitude, the random numbers and the sensor (as test_no_alloc).
dipole_add_catch_test(test_no_alloc_sensor test_no_alloc_sensor.cpp NO_PCH)
target_compile_options(test_no_alloc_sensor PRIVATE -UNDEBUG)  # Eigen's malloc guard needs it
# The sensor headers under flight-software rules (as test_flight_rules).
dipole_add_flight_rules_test(flight_rules_sensor compile_only/flight_rules_sensor.cpp)
# The same bytes with and without FMA contraction (x86-64 with GCC or Clang).
add_executable(test_sensor_bytes sensor_bytes.cpp)
target_link_libraries(test_sensor_bytes PRIVATE dipole::dipole)
dipole_set_warnings(test_sensor_bytes)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_executable(test_sensor_bytes_fma sensor_bytes.cpp)
  target_link_libraries(test_sensor_bytes_fma PRIVATE dipole::dipole)
  target_compile_options(test_sensor_bytes_fma PRIVATE -mfma -ffp-contract=fast)
  target_compile_definitions(test_sensor_bytes_fma PRIVATE DIPOLE_NEEDS_FMA)
  dipole_set_warnings(test_sensor_bytes_fma)
  add_test(NAME sensor_bytes_fma_contraction
    COMMAND bash -c "want=$(\"$0\") || exit 1; got=$(\"$1\"); rc=$?; [ $rc -eq 77 ] && exit 77; echo \"$want $got\"; [ $rc -eq 0 ] && [ \"$want\" = \"$got\" ]"
            "$<TARGET_FILE:test_sensor_bytes>" "$<TARGET_FILE:test_sensor_bytes_fma>")
  set_tests_properties(sensor_bytes_fma_contraction PROPERTIES SKIP_RETURN_CODE 77)
endif()

# --help, --version and command-line errors of every app (dipole/io/usage.hpp), docs/cli.md's
# usage blocks against what the apps print, and the README's C++ examples against tests/consumer.
if(_dipole_have_apps)
  dipole_add_catch_test(test_app_help test_app_help.cpp AREA test_tools)
endif()

# The Python package's pytest tests (python/tests) against this build's apps, so that a plain
# ctest is the whole suite: scripts/test-python --offline rebuilds the package in
# build/python-venv (made by scripts/test-python or scripts/test, which fetch its requirements)
# and runs pytest; without that venv the entry is skipped (exit 77), visibly.
if(_dipole_have_apps)
  add_test(NAME python_tests COMMAND "${PROJECT_SOURCE_DIR}/scripts/test-python" --offline)
  set_tests_properties(python_tests PROPERTIES
    ENVIRONMENT "DIPOLE_APPS_DIR=$<TARGET_FILE_DIR:dipole-csv>" SKIP_RETURN_CODE 77
    LABELS python)
endif()

# --- Time scales and Earth orientation (include/dipole/time.hpp, earth_orientation.hpp) -------
foreach(_t test_time test_frame_angles test_nutation_table)
  dipole_add_catch_test(${_t} ${_t}.cpp AREA test_sgp4_time_frames)
endforeach()
target_compile_definitions(test_sgp4_time_frames PRIVATE
  DIPOLE_NUTATION_TABLE="${PROJECT_SOURCE_DIR}/data/iau2000b_nutation_77.txt")
# No allocation in the time and frame functions (Eigen's malloc guard needs NDEBUG off).
dipole_add_catch_test(test_time_frames_noalloc test_time_frames_noalloc.cpp NO_PCH)
target_compile_options(test_time_frames_noalloc PRIVATE -UNDEBUG)
# Against ERFA (Debian: liberfa-dev), a test-only oracle like GeographicLib.
find_library(DIPOLE_ERFA_LIBRARY NAMES erfa)
find_path(DIPOLE_ERFA_INCLUDE_DIR erfa.h)
if(DIPOLE_ERFA_LIBRARY AND DIPOLE_ERFA_INCLUDE_DIR)
  foreach(_t test_time_erfa test_earth_orientation_erfa test_sun_erfa)
    dipole_add_catch_test(${_t} ${_t}.cpp AREA test_sgp4_time_frames)
  endforeach()
  target_include_directories(test_sgp4_time_frames SYSTEM PRIVATE "${DIPOLE_ERFA_INCLUDE_DIR}")
  target_link_libraries(test_sgp4_time_frames PRIVATE "${DIPOLE_ERFA_LIBRARY}")
  set(_dipole_have_erfa TRUE)
else()
  set(_dipole_have_erfa FALSE)
endif()
dipole_require_test_tool(ERFA _dipole_have_erfa
  "ERFA not found (Debian: liberfa-dev): test_time_erfa, test_earth_orientation_erfa and test_sun_erfa are not built")
# The same headers under flight-software rules (as test_flight_rules).
dipole_add_flight_rules_test(flight_rules_time compile_only/flight_rules_time.cpp)
# Trajectory interpolation (include/dipole/trajectory_interpolation.hpp).
dipole_add_catch_test(test_trajectory_interpolation test_trajectory_interpolation.cpp
  AREA test_sgp4_time_frames)
# The trajectory batch against the one-sample field (include/dipole/trajectory_field.hpp).
dipole_add_catch_test(test_trajectory_batch test_trajectory_batch.cpp AREA test_sgp4_time_frames)
# The exact-instant overloads of the trajectory code against its UTC Julian date path, bit for bit.
dipole_add_catch_test(test_trajectory_instant test_trajectory_instant.cpp AREA test_sgp4_time_frames)
# --- end of time scales, Earth orientation and trajectory interpolation ---

# Every public and detail header in one TU with -Wshadow -Werror, and a check that the TU does
# list every header under include/dipole.
add_executable(test_all_headers compile_only/all_headers.cpp)
target_link_libraries(test_all_headers PRIVATE dipole::dipole)
dipole_set_warnings(test_all_headers)
target_compile_options(test_all_headers PRIVATE -Wshadow)
add_test(NAME all_headers COMMAND test_all_headers)
add_test(NAME all_headers_listed
  COMMAND bash -c "cd \"$0\" && for h in dipole/*.hpp dipole/detail/*.hpp; do grep -qx \"#include \\\"$h\\\"\" \"$1\" || { echo \"missing: $h\"; exit 1; }; done"
          "${PROJECT_SOURCE_DIR}/include" "${CMAKE_CURRENT_SOURCE_DIR}/compile_only/all_headers.cpp")
set_tests_properties(all_headers_listed PROPERTIES LABELS source)

# --- dipole-track: the field along an ephemeris, against ERFA + GeographicLib, as a tool -----
if(_dipole_have_apps AND DIPOLE_ERFA_LIBRARY AND DIPOLE_ERFA_INCLUDE_DIR AND
   DIPOLE_GEOGRAPHICLIB_LIBRARY AND DIPOLE_GEOGRAPHICLIB_INCLUDE_DIR)
  dipole_add_catch_test(test_dipole_track test_dipole_track.cpp AREA test_tools)
  # --tle: python-sgp4's states (tests/data) through ERFA's GMST82 and GeographicLib's IGRF-14.
  dipole_add_catch_test(test_dipole_track_tle test_dipole_track_tle.cpp AREA test_tools)
  # --eop: each row against the run with the instant's values as constants, dX, dY by ERFA.
  dipole_add_catch_test(test_dipole_track_eop test_dipole_track_eop.cpp AREA test_tools)
  target_include_directories(test_tools SYSTEM PRIVATE "${DIPOLE_ERFA_INCLUDE_DIR}"
    "${DIPOLE_GEOGRAPHICLIB_INCLUDE_DIR}")
  target_link_libraries(test_tools PRIVATE "${DIPOLE_ERFA_LIBRARY}"
    "${DIPOLE_GEOGRAPHICLIB_LIBRARY}")
endif()
# The attitude (--frame body) and magnetometer columns of dipole-track, as a tool.
if(_dipole_have_apps)
  dipole_add_catch_test(test_dipole_track_sensor test_dipole_track_sensor.cpp AREA test_tools)
  # dipole-calibrate end to end on dipole-track's readings, and its refusals.
  dipole_add_catch_test(test_dipole_calibrate test_dipole_calibrate.cpp AREA test_tools)
  # On the whole program, as the other apps' paths: a source with definitions of its own would
  # stay out of the unity build (cmake/dipoleCatch2.cmake).
  target_compile_definitions(test_tools PRIVATE
    DIPOLE_CALIBRATE_EXE="$<TARGET_FILE:dipole-calibrate>")
  dipole_add_catch_test(test_dipole_track_sun test_dipole_track_sun.cpp AREA test_tools)
  # --gp: OMM KVN, CelesTrak CSV and TLEs, the selectors and refusals, against python-sgp4.
  dipole_add_catch_test(test_dipole_track_gp test_dipole_track_gp.cpp AREA test_tools)
  # --gp --all: every set of a file on one grid, each as its --norad run, against python-sgp4;
  # a set that decays mid-grid, --skip-failed, the conflicts.
  dipole_add_catch_test(test_dipole_track_gp_all test_dipole_track_gp_all.cpp AREA test_tools)
  # --leap-seconds: a fictitious leap second's 23:59:60 row, t_s and decimal year by hand.
  dipole_add_catch_test(test_dipole_track_leap test_dipole_track_leap.cpp AREA test_tools)
endif()
# The plot script draws its PNG from its own day-long ISS-like ephemeris.
if(TARGET dipole-track AND DIPOLE_GNUPLOT)
  add_test(NAME plot_track_script
    COMMAND bash -c "set -e; d=$(mktemp -d); DIPOLE_TRACK=\"$0\" \"$1\" '' \"$d/t.png\"; s=$(stat -c %s \"$d/t.png\"); rm -rf \"$d\"; test \"$s\" -gt 10000"
            "$<TARGET_FILE:dipole-track>" "${PROJECT_SOURCE_DIR}/scripts/plot_track")
  set_tests_properties(plot_track_script PROPERTIES LABELS tool)
endif()
# The trajectory-field headers under flight-software rules (as test_flight_rules).
dipole_add_flight_rules_test(flight_rules_track compile_only/flight_rules_track.cpp)
# The exact instant (include/dipole/instant.hpp): text in every scale, Unix time, leap seconds.
dipole_add_catch_test(test_instant test_instant.cpp AREA test_sgp4_time_frames)
# The field at points in their NED frame, each at its own year (include/dipole/ned_field.hpp).
dipole_add_catch_test(test_ned_field test_ned_field.cpp AREA test_igrf)
# The field in body axes (include/dipole/body_field.hpp) against its definition.
dipole_add_catch_test(test_body_field test_body_field.cpp AREA test_sensor)
# Issue 24: dipole-track's inputs against independent expectations (REF_FRAME and ERFA's frame
# bias, Lagrange of each degree, the useable span, the sensor index, TEME velocities and rate,
# the geodetic columns against GeographicLib), in the tools' program, which links ERFA and
# GeographicLib where both are found.
if(_dipole_have_apps AND DIPOLE_ERFA_LIBRARY AND DIPOLE_ERFA_INCLUDE_DIR AND
   DIPOLE_GEOGRAPHICLIB_LIBRARY AND DIPOLE_GEOGRAPHICLIB_INCLUDE_DIR)
  dipole_add_catch_test(test_track_inputs test_track_inputs.cpp AREA test_tools)
endif()
# Every Catch2 test case is exactly one ctest entry (after the last dipole_add_catch_test).
dipole_catch_discovery_check()
