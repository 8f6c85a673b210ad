add_executable(dipole-csv dipole-csv.cpp)
find_package(Threads REQUIRED)
target_link_libraries(dipole-csv PRIVATE dipole::dipole Threads::Threads)
dipole_set_warnings(dipole-csv)
if(DIPOLE_INSTALL)
  install(TARGETS dipole-csv RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif()

# --- B-dot detumbling example; not installed. ---
add_executable(bdot_example bdot_example.cpp)
target_link_libraries(bdot_example PRIVATE dipole::dipole)
dipole_set_warnings(bdot_example)

# --- dipole-field: the field at given points (IGRF-14 or its epoch dipole) -----------------
add_executable(dipole-field dipole-field.cpp)
target_link_libraries(dipole-field PRIVATE dipole::dipole)
dipole_set_warnings(dipole-field)
if(DIPOLE_INSTALL)
  install(TARGETS dipole-field RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif()

# --- dipole-track: the field along an ephemeris (CSV or CCSDS OEM) --------------------------
add_executable(dipole-track dipole-track.cpp)
target_link_libraries(dipole-track PRIVATE dipole::dipole Threads::Threads)
dipole_set_warnings(dipole-track)
if(DIPOLE_INSTALL)
  install(TARGETS dipole-track RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif()

# The C++ runtime linked statically: a shorter start-up (cmake/dipoleStaticRuntime.cmake).
include(dipoleStaticRuntime)
dipole_use_static_runtime(dipole-csv bdot_example dipole-field dipole-track)
