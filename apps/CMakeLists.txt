# The programs: each main() parses its flags, calls the library and the io layer, and writes.

# dipole_add_app(<name>): the program <name> from <name>.cpp on dipole::io (and the calibration
# compiled once, dipole_precompiled), with our warnings,
# installed to the bin directory when DIPOLE_INSTALL is on.
function(dipole_add_app name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE dipole::io dipole_precompiled)
  dipole_set_warnings(${name})
  if(DIPOLE_INSTALL)
    install(TARGETS ${name} RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
  endif()
endfunction()

# --- dipole-csv: the field along a circular orbit ------------------------------------------
dipole_add_app(dipole-csv)

# --- dipole-field: the field at given points (IGRF-14 or its epoch dipole) -----------------
dipole_add_app(dipole-field)

# --- dipole-track: the field along an ephemeris (CSV or CCSDS OEM) --------------------------
dipole_add_app(dipole-track)

# --- dipole-calibrate: the magnetometer's bias and matrix against the model field -----------
dipole_add_app(dipole-calibrate)

# The C++ runtime linked statically: a shorter start-up (cmake/dipoleStaticRuntime.cmake).
include(dipoleStaticRuntime)
dipole_use_static_runtime(dipole-csv dipole-field dipole-track dipole-calibrate)
