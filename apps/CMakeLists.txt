# The programs: each main() parses its flags, calls the library and the io layer, and writes.
add_executable(dipole-csv dipole-csv.cpp)
target_link_libraries(dipole-csv PRIVATE dipole::io)
dipole_set_warnings(dipole-csv)
if(DIPOLE_INSTALL)
  install(TARGETS dipole-csv RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif()

# --- dipole-field: the field at given points (IGRF-14 or its epoch dipole) -----------------
add_executable(dipole-field dipole-field.cpp)
target_link_libraries(dipole-field PRIVATE dipole::io)
dipole_set_warnings(dipole-field)
if(DIPOLE_INSTALL)
  install(TARGETS dipole-field RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif()

# --- dipole-track: the field along an ephemeris (CSV or CCSDS OEM) --------------------------
add_executable(dipole-track dipole-track.cpp)
target_link_libraries(dipole-track PRIVATE dipole::io)
dipole_set_warnings(dipole-track)
if(DIPOLE_INSTALL)
  install(TARGETS dipole-track RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif()

# --- dipole-calibrate: the magnetometer's bias and matrix against the model field -----------
add_executable(dipole-calibrate dipole-calibrate.cpp)
target_link_libraries(dipole-calibrate PRIVATE dipole::io)
dipole_set_warnings(dipole-calibrate)
if(DIPOLE_INSTALL)
  install(TARGETS dipole-calibrate RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif()

# The C++ runtime linked statically: a shorter start-up (cmake/dipoleStaticRuntime.cmake).
include(dipoleStaticRuntime)
dipole_use_static_runtime(dipole-csv dipole-field dipole-track dipole-calibrate)
