# libFuzzer targets (clang only): configure with the "fuzz" preset, run with scripts/fuzz.
# Each fuzz_<name>.cpp has its seed corpus in corpus/<name>/. The readers live in dipole::io's
# library (io/src): it gets the targets' coverage instrumentation and sanitizers too.
target_compile_options(dipole_io PRIVATE -fsanitize=fuzzer-no-link,address,undefined -g -O1)
foreach(_name csv_args point_line tle ephemeris oem attitude gp omm omm_xml gp_json sh_coefficients
              shc eop_finals eop_c04 eop_c04_14 eop_csv leap_seconds readings)
  add_executable(fuzz_${_name} fuzz_${_name}.cpp)
  target_link_libraries(fuzz_${_name} PRIVATE dipole::io)
  target_compile_options(fuzz_${_name} PRIVATE -fsanitize=fuzzer,address,undefined -g -O1)
  target_link_options(fuzz_${_name} PRIVATE -fsanitize=fuzzer,address,undefined)
  dipole_set_warnings(fuzz_${_name})
endforeach()
