# dipole::io: the formats around the physics. Readers (ephemeris CSV, CCSDS OEM, TLE files,
# attitude CSV, dipole-field's point lines), writers (CSV with the shortest-digits formatter,
# .npy, the atomic output file, write-behind, the row stream and its worker threads) and the
# strict flag parser with its generated help. Header-only, on top of dipole::dipole; the core
# never includes it (docs/style.md, "The three layers"). The GP readers parse OMM XML with
# pugixml (its static library: no run-time library for the apps) and JSON with nlohmann/json
# (header-only); Debian libpugixml-dev, nlohmann-json3-dev (README, "Dependencies").
find_package(Threads REQUIRED)
find_package(pugixml REQUIRED CONFIG)
find_package(nlohmann_json 3.2 REQUIRED CONFIG)
add_library(dipole_io INTERFACE)
add_library(dipole::io ALIAS dipole_io)
set_target_properties(dipole_io PROPERTIES EXPORT_NAME io)
target_link_libraries(dipole_io INTERFACE dipole::dipole Threads::Threads pugixml::static
  nlohmann_json::nlohmann_json)
target_include_directories(dipole_io INTERFACE
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
