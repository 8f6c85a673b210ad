// The benchmark program's main: Google Benchmark's, plus the build in the JSON context.
#include <benchmark/benchmark.h>

#include "dipole/version.hpp"

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::AddCustomContext("dipole_version", dipole::version_string);
#if defined(__VERSION__)
  benchmark::AddCustomContext("compiler", __VERSION__);
#endif
  benchmark::AddCustomContext("build_type", DIPOLE_BENCH_BUILD_TYPE);
  benchmark::AddCustomContext("cxx_flags", DIPOLE_BENCH_CXX_FLAGS);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
