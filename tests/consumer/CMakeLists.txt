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

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE dipole::dipole)
