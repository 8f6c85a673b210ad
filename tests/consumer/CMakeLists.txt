# A downstream project: uses dipole via find_package (after cmake --install) or, with
# -DDIPOLE_SOURCE_DIR=..., via add_subdirectory, as a user's project would.
cmake_minimum_required(VERSION 3.21)
project(dipole_consumer LANGUAGES CXX)

if(DIPOLE_SOURCE_DIR)
  add_subdirectory("${DIPOLE_SOURCE_DIR}" dipole-build)
  if(TARGET test_reference OR TARGET dipole-csv)
    message(FATAL_ERROR "dipole built its tests or apps as a subproject")
  endif()
else()
  find_package(dipole 0.1 REQUIRED)
endif()

# The README's two C++ examples (tests/test_app_help.cpp checks they are the README's code).
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE dipole::dipole)
add_executable(consumer_track readme_track.cpp)
target_link_libraries(consumer_track PRIVATE dipole::dipole)
