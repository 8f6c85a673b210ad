include(dipoleCatch2)

add_library(dipole_test_support INTERFACE)
target_include_directories(dipole_test_support INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(dipole_test_support INTERFACE
  DIPOLE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

dipole_add_catch_test(test_reference test_reference.cpp)
dipole_add_catch_test(test_unit_norm test_unit_norm.cpp)
dipole_add_catch_test(test_vector_check test_vector_check.cpp)
dipole_add_catch_test(test_identities test_identities.cpp)
dipole_add_catch_test(test_params test_params.cpp)
dipole_add_catch_test(test_autodiff test_autodiff.cpp)
dipole_add_catch_test(test_scalar_types test_scalar_types.cpp test_scalar_types_b.cpp)

# Flight-software rules: core headers without exceptions, RTTI or iostream, run as a test.
add_executable(test_flight_rules compile_only/flight_rules.cpp)
target_link_libraries(test_flight_rules PRIVATE dipole::dipole)
target_compile_definitions(test_flight_rules PRIVATE EIGEN_NO_IO)
target_compile_options(test_flight_rules PRIVATE -fno-exceptions -fno-rtti)
dipole_set_warnings(test_flight_rules)
add_test(NAME flight_rules COMMAND test_flight_rules)

# Must-not-compile: an integer scalar stops at the static_assert with its message.
add_test(NAME compile_fail_integer_scalar
  COMMAND "${CMAKE_COMMAND}" --build "${CMAKE_BINARY_DIR}" --target dipole_compile_fail_integer
          --config $<CONFIG>)
set_tests_properties(compile_fail_integer_scalar PROPERTIES
  PASS_REGULAR_EXPRESSION "the scalar type must be float, double, long double")
add_executable(dipole_compile_fail_integer EXCLUDE_FROM_ALL compile_fail/integer_scalar.cpp)
target_link_libraries(dipole_compile_fail_integer PRIVATE dipole::dipole)

# Batch evaluation (include/dipole/batch.hpp): against the scalar path, and without allocation.
dipole_add_catch_test(test_batch test_batch.cpp)
dipole_add_catch_test(test_batch_noalloc test_batch_noalloc.cpp)
