

# --- dipole-field: the field at given points (IGRF-14 or its epoch dipole) -----------------
add_executable(dipole-field dipole-field.cpp)
target_link_libraries(dipole-field PRIVATE dipole::dipole)
dipole_set_warnings(dipole-field)
if(DIPOLE_INSTALL)
  install(TARGETS dipole-field RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif()
