# dipole::io: the formats around the physics. Readers (ephemeris CSV, CCSDS OEM, TLE files,
# attitude CSV, dipole-field's point lines), writers (CSV with the shortest-digits formatter,
# .npy, the atomic output file, write-behind, the row stream and its worker threads) and the
# strict flag parser with its generated help. A static library on top of dipole::dipole; the core
# never includes it (docs/style.md, "The three layers"). The GP readers parse OMM XML with
# pugixml (its static library: no run-time library for the apps) and JSON with nlohmann/json
# (header-only, in io/src only); Debian libpugixml-dev, nlohmann-json3-dev (README, "Dependencies").
find_package(Threads REQUIRED)
find_package(pugixml REQUIRED CONFIG)
find_package(nlohmann_json 3.2 REQUIRED CONFIG)
# The readers', writers' and flag tables' functions are compiled once, here (io/src/<header>.cpp),
# not again in every program that includes the headers; templates stay in the headers.
# Position-independent: the Python module and the MEX files link it into shared objects.
set(DIPOLE_IO_SOURCES
  src/calibrate_cli.cpp
  src/compare_report.cpp
  src/csv_cli.cpp
  src/csv_request.cpp
  src/csv_writer.cpp
  src/eop_reader.cpp
  src/ephemeris_file.cpp
  src/field_cli.cpp
  src/field_request.cpp
  src/field_rows.cpp
  src/flag_parser.cpp
  src/gp_fields.cpp
  src/gp_json.cpp
  src/gp_reader.cpp
  src/leap_second_reader.cpp
  src/model_sets.cpp
  src/npy_writer.cpp
  src/omm_xml.cpp
  src/orbit_source.cpp
  src/output_target.cpp
  src/point_line.cpp
  src/readings_file.cpp
  src/sensor_columns.cpp
  src/sh_coefficient_file.cpp
  src/sha1.cpp
  src/shortest_double.cpp
  src/strict_number.cpp
  src/text_file.cpp
  src/tle_source.cpp
  src/track_cli.cpp
  src/track_request.cpp
  src/usage.cpp
)
list(TRANSFORM DIPOLE_IO_SOURCES PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/")
set(DIPOLE_IO_SOURCES "${DIPOLE_IO_SOURCES}" PARENT_SCOPE)
add_library(dipole_io STATIC ${DIPOLE_IO_SOURCES})
add_library(dipole::io ALIAS dipole_io)
# Compiled as two unity translation units (16 sources each): each source alone parses the core's
# and Eigen's headers again, 3-6 s of CPU apiece; the 32 together parse them in 8 s
# (docs/test-time.md, "The io layer compiled once").
set_target_properties(dipole_io PROPERTIES EXPORT_NAME io POSITION_INDEPENDENT_CODE ON
  UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 16)
target_compile_features(dipole_io PUBLIC cxx_std_17)
# nlohmann/json and pugixml are included by io/src only (gp_json.cpp, omm_xml.cpp); a static
# library's private dependencies still reach its users' link line.
target_link_libraries(dipole_io PUBLIC dipole::dipole Threads::Threads
  PRIVATE pugixml::static nlohmann_json::nlohmann_json)
target_include_directories(dipole_io PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
# A guest project (add_subdirectory) compiles the library only if one of its targets links it.
if(NOT PROJECT_IS_TOP_LEVEL)
  set_target_properties(dipole_io PROPERTIES EXCLUDE_FROM_ALL ON)
endif()
