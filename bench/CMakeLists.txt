# The benchmark programs (Google Benchmark; Debian's libbenchmark-dev). Benchmarks are programs,
# not timed tests: bench/run builds the `bench` preset, runs them with repetitions and prints
# the medians as ratios against baselines measured in the same run.
#
# To add figures: add sources to dipole_bench (target_sources) and give each benchmark a label
# "vs=<baseline benchmark name>[,<another>]" (state.SetLabel); bench/run prints one table row
# per (benchmark, baseline) pair. Items are samples or rows: call state.SetItemsProcessed.
find_package(benchmark REQUIRED)
include(dipoleWarnings)

add_executable(dipole_bench main.cpp bench_field.cpp bench_csv.cpp)
target_link_libraries(dipole_bench PRIVATE dipole::dipole benchmark::benchmark)
# The CSV benchmarks measure the apps' own writer (dipole/io/csv_writer.hpp, row_stream.hpp).
target_link_libraries(dipole_bench PRIVATE dipole::io)
string(TOUPPER "${CMAKE_BUILD_TYPE}" _dipole_bench_config)
target_compile_definitions(dipole_bench PRIVATE
  DIPOLE_BENCH_CXX_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_dipole_bench_config}}"
  DIPOLE_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
dipole_set_warnings(dipole_bench)

include(${CMAKE_CURRENT_SOURCE_DIR}/igrf.cmake OPTIONAL)

# dipole_bench_sh_model: WMMHR2025 read at run time (degree 133), the one-point path, the batch
# and a grid row's circle synthesis, against GeographicLib's MagneticModel and MagneticCircle on
# the same points (bench/bench_sh_model.cpp). Needs GeographicLib (found by igrf.cmake).
if(DIPOLE_GEOGRAPHICLIB_LIBRARY AND DIPOLE_GEOGRAPHICLIB_INCLUDE_DIR)
  add_executable(dipole_bench_sh_model bench_sh_model.cpp)
  target_link_libraries(dipole_bench_sh_model PRIVATE dipole::io benchmark::benchmark
    "${DIPOLE_GEOGRAPHICLIB_LIBRARY}")
  target_include_directories(dipole_bench_sh_model SYSTEM PRIVATE
    "${DIPOLE_GEOGRAPHICLIB_INCLUDE_DIR}")
  target_compile_definitions(dipole_bench_sh_model PRIVATE
    DIPOLE_BENCH_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    DIPOLE_BENCH_GEOGRAPHICLIB_DIR="${PROJECT_SOURCE_DIR}/tests/data/geographiclib")
  dipole_set_warnings(dipole_bench_sh_model)
endif()

# SGP4/SDP4 propagation and initialisation (bench/bench_sgp4.cpp).
target_sources(dipole_bench PRIVATE bench_sgp4.cpp)

# Raw magnetometer samples for bench/mag_vs_basilisk.sh (a data source, not a benchmark).
add_executable(dipole_mag_samples mag_samples.cpp)
set_target_properties(dipole_mag_samples PROPERTIES OUTPUT_NAME dipole-mag-samples)
target_link_libraries(dipole_mag_samples PRIVATE dipole::io)
dipole_set_warnings(dipole_mag_samples)

# Our SGP4 states at the benchmark's times, which bench/sgp4_vs_wheel.py checks against the
# `sgp4` wheel before it times both (not a benchmark program: bench/run runs it through that
# script).
add_executable(sgp4_states sgp4_states.cpp)
target_link_libraries(sgp4_states PRIVATE dipole::dipole)
dipole_set_warnings(sgp4_states)

# States per second of the SGP4 batch at each simd level against the scalar loop, near-Earth
# and deep-space apart (bench/sgp4_batch_vs_wheel.py runs it next to the `sgp4` wheel).
add_executable(sgp4_batch_rate sgp4_batch_rate.cpp)
target_link_libraries(sgp4_batch_rate PRIVATE dipole::io)
dipole_set_warnings(sgp4_batch_rate)

# dipole-track's peer for bench/track_vs_peer.sh: the same job from ERFA (eraC2t06a) and
# GeographicLib's MagneticModel, as a user would assemble it (no dipole code). Built only when
# both are found (Debian: liberfa-dev, libgeographiclib-dev); the script says so otherwise.
find_library(DIPOLE_ERFA_LIBRARY NAMES erfa)
find_path(DIPOLE_ERFA_INCLUDE_DIR erfa.h)
if(DIPOLE_ERFA_LIBRARY AND DIPOLE_ERFA_INCLUDE_DIR AND DIPOLE_GEOGRAPHICLIB_LIBRARY AND
   DIPOLE_GEOGRAPHICLIB_INCLUDE_DIR)
  add_executable(dipole_track_peer track_peer.cpp)
  set_target_properties(dipole_track_peer PROPERTIES OUTPUT_NAME dipole-track-peer)
  target_include_directories(dipole_track_peer SYSTEM PRIVATE "${DIPOLE_ERFA_INCLUDE_DIR}"
    "${DIPOLE_GEOGRAPHICLIB_INCLUDE_DIR}")
  target_link_libraries(dipole_track_peer PRIVATE "${DIPOLE_ERFA_LIBRARY}"
    "${DIPOLE_GEOGRAPHICLIB_LIBRARY}")
  target_compile_definitions(dipole_track_peer PRIVATE
    DIPOLE_BENCH_GEOGRAPHICLIB_DIR="${PROJECT_SOURCE_DIR}/tests/data/geographiclib")
  dipole_set_warnings(dipole_track_peer)
else()
  message(WARNING "ERFA or GeographicLib not found (Debian: liberfa-dev, libgeographiclib-dev): "
    "dipole-track-peer is not built and bench/track_vs_peer.sh cannot run")
endif()

# format_shortest (dipole/io/shortest_double.hpp) against std::to_chars over 10^9 random doubles and
# every float, and the time per value of both (not a benchmark of dipole_bench: a checker that
# exits 1 on a mismatch; tests/test_shortest_double.cpp is its small, always-run part).
add_executable(check_shortest check_shortest.cpp)
target_link_libraries(check_shortest PRIVATE dipole::io)
dipole_set_warnings(check_shortest)

# When a second thread really runs beside its creator, started by std::thread or by
# dipole/io/worker_threads.hpp (a program, not a benchmark of dipole_bench; bench/run prints it).
add_executable(thread_start thread_start.cpp)
target_link_libraries(thread_start PRIVATE dipole::io)
dipole_set_warnings(thread_start)
