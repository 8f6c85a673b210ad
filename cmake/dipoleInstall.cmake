# Install and export rules for dipole::dipole (header-only) and dipole::io (a static library)
# (docs/style.md, point 2).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(DIPOLE_CMAKE_INSTALL_DIR "${CMAKE_INSTALL_DATAROOTDIR}/cmake/dipole"
  CACHE STRING "Where dipoleConfig.cmake is installed")

# The whole tree, include/dipole/detail/ (the generated table, the synthesis' factors) included:
# the public headers include them.
install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/dipole"
  DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
# The io layer's headers beside the library's (include/dipole/io/), in the same export set.
install(DIRECTORY "${PROJECT_SOURCE_DIR}/io/include/dipole/io"
  DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/dipole")
# The generated WMMHR2025 table (CMake option DIPOLE_WMMHR) beside the checked-in ones.
if(DIPOLE_WMMHR)
  install(FILES "${PROJECT_BINARY_DIR}/generated/include/dipole/detail/wmmhr2025_coefficients.hpp"
          DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/dipole/detail")
endif()
install(TARGETS dipole dipole_io EXPORT dipoleTargets)
install(EXPORT dipoleTargets NAMESPACE dipole:: DESTINATION "${DIPOLE_CMAKE_INSTALL_DIR}")

configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/dipoleConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/dipoleConfig.cmake"
  INSTALL_DESTINATION "${DIPOLE_CMAKE_INSTALL_DIR}")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/dipoleConfigVersion.cmake"
  COMPATIBILITY SameMajorVersion)  # not ARCH_INDEPENDENT: dipole::io is compiled
install(FILES "${PROJECT_BINARY_DIR}/dipoleConfig.cmake"
  "${PROJECT_BINARY_DIR}/dipoleConfigVersion.cmake"
  DESTINATION "${DIPOLE_CMAKE_INSTALL_DIR}")

# The build tree is a usable package too (as fmt does).
export(EXPORT dipoleTargets NAMESPACE dipole:: FILE "${PROJECT_BINARY_DIR}/dipoleTargets.cmake")
