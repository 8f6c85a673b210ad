# The B-dot detumbling example (examples/bdot_example.cpp): built and tested, not installed.
add_executable(bdot_example bdot_example.cpp)
target_link_libraries(bdot_example PRIVATE dipole::io)
dipole_set_warnings(bdot_example)
include(dipoleStaticRuntime)
dipole_use_static_runtime(bdot_example)

# The attitude loop (examples/attitude_loop_example.cpp): a TLE, the sensors, the MEKF from 30 deg.
add_executable(attitude_loop_example attitude_loop_example.cpp)
target_link_libraries(attitude_loop_example PRIVATE dipole::dipole dipole_precompiled)
dipole_set_warnings(attitude_loop_example)
