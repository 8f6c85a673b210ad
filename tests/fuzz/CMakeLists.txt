# libFuzzer targets (clang only): configure with the "fuzz" preset, run with scripts/fuzz.
add_executable(fuzz_csv_args fuzz_csv_args.cpp)
target_include_directories(fuzz_csv_args PRIVATE "${PROJECT_SOURCE_DIR}/apps")
target_link_libraries(fuzz_csv_args PRIVATE dipole::dipole)
target_compile_options(fuzz_csv_args PRIVATE -fsanitize=fuzzer,address,undefined -g -O1)
target_link_options(fuzz_csv_args PRIVATE -fsanitize=fuzzer,address,undefined)
dipole_set_warnings(fuzz_csv_args)

add_executable(fuzz_point_line fuzz_point_line.cpp)
target_include_directories(fuzz_point_line PRIVATE "${PROJECT_SOURCE_DIR}/apps")
target_link_libraries(fuzz_point_line PRIVATE dipole::dipole)
target_compile_options(fuzz_point_line PRIVATE -fsanitize=fuzzer,address,undefined -g -O1)
target_link_options(fuzz_point_line PRIVATE -fsanitize=fuzzer,address,undefined)
dipole_set_warnings(fuzz_point_line)
