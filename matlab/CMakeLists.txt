# The MEX files for MATLAB and Octave (matlab/*.cpp, the MEX API of mex.h that both share),
# built with Octave's mkoctfile --mex when it is found, else with MATLAB's (FindMatlab), into
# <build>/matlab beside their help files (the .m files), so that addpath(<build>/matlab) is all
# a session needs. Inside MATLAB or Octave without CMake: matlab/build_dipole.m.
set(DIPOLE_MEX_FUNCTIONS dipole_orbit_field dipole_field dipole_track)
set(DIPOLE_MEX_DIR "${CMAKE_CURRENT_BINARY_DIR}")

find_program(DIPOLE_MKOCTFILE NAMES mkoctfile)
find_program(DIPOLE_OCTAVE_CLI NAMES octave-cli)

# The io layer's packages again: their imported targets are local to io/'s directory.
find_package(pugixml REQUIRED CONFIG)
find_package(nlohmann_json 3.2 REQUIRED CONFIG)
set(_eigen_dirs "")
get_target_property(_eigen_dirs Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
set(_pugixml_dirs "")
if(TARGET pugixml::shared)
  set(_pugixml_target pugixml::shared)
else()
  set(_pugixml_target pugixml::static)
endif()
get_target_property(_pugixml_dirs ${_pugixml_target} INTERFACE_INCLUDE_DIRECTORIES)
get_target_property(_json_dirs nlohmann_json::nlohmann_json INTERFACE_INCLUDE_DIRECTORIES)

foreach(_f ${DIPOLE_MEX_FUNCTIONS})
  configure_file("${CMAKE_CURRENT_SOURCE_DIR}/${_f}.m" "${DIPOLE_MEX_DIR}/${_f}.m" COPYONLY)
endforeach()

if(NOT DIPOLE_BUILD_MEX)
  message(STATUS "MEX files not built: DIPOLE_BUILD_MEX is OFF")
elseif(DIPOLE_MKOCTFILE)
  # Our warnings as errors on our sources; the outside headers (Eigen, pugixml, nlohmann/json)
  # as system headers. mkoctfile adds its own -I for Octave's headers and -fPIC.
  set(_flags -O2 -DNDEBUG -std=c++17 ${DIPOLE_WARNINGS})
  foreach(_dir ${_eigen_dirs} ${_pugixml_dirs} ${_json_dirs})
    if(_dir AND NOT _dir MATCHES "^/usr/include/?$")
      list(APPEND _flags -isystem "${_dir}")
    endif()
  endforeach()
  # The definitions dipole::io's library was compiled with (WMMHR2025 built in or not), so that
  # the MEX files' view of its headers is the library's.
  if(DIPOLE_WMMHR)
    list(APPEND _flags -DDIPOLE_HAS_WMMHR2025=1 "-I${PROJECT_BINARY_DIR}/generated/include")
  endif()
  list(JOIN _flags " " _flags_text)
  set(_outputs "")
  foreach(_f ${DIPOLE_MEX_FUNCTIONS})
    set(_out "${DIPOLE_MEX_DIR}/${_f}.mex")
    # The io layer's static library (position-independent), then pugixml for the GP reader's
    # OMM XML, which the library's objects need where a MEX file reaches them.
    set(_libs "$<TARGET_FILE:dipole_io>" "-L$<TARGET_FILE_DIR:${_pugixml_target}>" -lpugixml)
    add_custom_command(
      OUTPUT "${_out}"
      COMMAND "${CMAKE_COMMAND}" -E env "CXX=${CMAKE_CXX_COMPILER}"
              "CXXFLAGS=${_flags_text} -MMD -MT ${_out} -MF ${_out}.d"
              "${DIPOLE_MKOCTFILE}" --mex
              "-I${PROJECT_SOURCE_DIR}/include" "-I${PROJECT_SOURCE_DIR}/io/include"
              "-I${CMAKE_CURRENT_SOURCE_DIR}"
              "${CMAKE_CURRENT_SOURCE_DIR}/${_f}.cpp" ${_libs} -o "${_out}"
      DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${_f}.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/dipole_mex.hpp"
              dipole_io
      DEPFILE "${_out}.d"
      COMMENT "mkoctfile --mex ${_f}.cpp"
      VERBATIM)
    list(APPEND _outputs "${_out}")
  endforeach()
  add_custom_target(dipole_mex ALL DEPENDS ${_outputs})
  set(DIPOLE_MEX_BUILT ON)
else()
  find_package(Matlab QUIET COMPONENTS MX_LIBRARY)
  if(Matlab_FOUND)
    foreach(_f ${DIPOLE_MEX_FUNCTIONS})
      matlab_add_mex(NAME ${_f} SRC "${_f}.cpp" LINK_TO dipole::io)
      target_include_directories(${_f} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
      set_target_properties(${_f} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${DIPOLE_MEX_DIR}")
      dipole_set_warnings(${_f})
    endforeach()
    add_custom_target(dipole_mex ALL DEPENDS ${DIPOLE_MEX_FUNCTIONS})
    set(DIPOLE_MEX_BUILT ON)
  else()
    message(STATUS "MEX files not built: neither Octave's mkoctfile (Debian: octave-dev) nor "
                   "MATLAB found")
  endif()
endif()

if(NOT DIPOLE_BUILD_TESTS)
  return()
endif()
# The Octave tests (tests/matlab): every function against the apps, run in octave-cli.
# Without Octave they are one ctest entry that reports itself skipped, with the reason.
if(DIPOLE_MEX_BUILT AND DIPOLE_MKOCTFILE AND DIPOLE_OCTAVE_CLI AND TARGET dipole-csv
   AND TARGET dipole-field AND TARGET dipole-track)
  set(_octave "${DIPOLE_OCTAVE_CLI}" --no-history --no-init-file --no-window-system --quiet)
  foreach(_t test_orbit_field test_field test_track test_errors test_memory test_report_run
             test_help)
    add_test(NAME octave_${_t}
      COMMAND ${CMAKE_COMMAND} -E env
              "DIPOLE_CSV=$<TARGET_FILE:dipole-csv>" "DIPOLE_FIELD=$<TARGET_FILE:dipole-field>"
              "DIPOLE_TRACK=$<TARGET_FILE:dipole-track>" "DIPOLE_SOURCE=${PROJECT_SOURCE_DIR}"
              ${_octave} --eval
              "addpath('${DIPOLE_MEX_DIR}', '${PROJECT_SOURCE_DIR}/tests/matlab'); ${_t}")
    set_tests_properties(octave_${_t} PROPERTIES LABELS "octave" TIMEOUT 300)
  endforeach()
else()
  set(_why "Octave's octave-cli and mkoctfile not found (Debian: octave, octave-dev)")
  if(NOT DIPOLE_BUILD_MEX)
    set(_why "DIPOLE_BUILD_MEX is OFF")
  endif()
  message(STATUS "Octave MEX tests skipped: ${_why}")
  add_test(NAME octave_tests_skipped
    COMMAND sh -c "echo \"octave tests skipped: $0\"; exit 77" "${_why}")
  set_tests_properties(octave_tests_skipped PROPERTIES SKIP_RETURN_CODE 77 LABELS "octave")
endif()
