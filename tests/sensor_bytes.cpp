// Prints a 64-bit FNV-1a hash of the bytes of 20000 samples of a full sensor (noise, drift,
// matrix, mounting, bias; before and after quantisation). Built twice by tests/CMakeLists.txt,
// once as usual and once with -mfma -ffp-contract=fast: the two must print the same hash, the
// claim of random.hpp and magnetometer.hpp that FMA contraction cannot change a bit.
// Exit code 77 (skipped) where the CPU has no FMA for the contracted build.
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "dipole/magnetometer.hpp"

int main() {
#if defined(DIPOLE_NEEDS_FMA) && (defined(__GNUC__) || defined(__clang__))
  if (!__builtin_cpu_supports("fma")) return 77;
#endif
  dipole::magnetometer_params<double> p;
  p.matrix << 1.01, 0.002, 0, -0.003, 0.99, 0.001, 0, 0.004, 1.0;
  p.mount_qw = 0.6;
  p.mount_qz = 0.8;
  p.bias_T << 1e-7, 0, -2e-7;
  p.noise_density_T_rtHz = 1e-9;
  p.drift_sigma_T = 1e-7;
  p.drift_tau_s = 100;
  p.sample_rate_Hz = 10;
  p.lsb_T = 1e-9;
  const dipole::magnetometer<double> m = dipole::make_magnetometer<double>(p).value;
  dipole::magnetometer_run<double> run(m, 0);
  std::uint64_t h = 1469598103934665603u;
  const auto mix = [&h](const dipole::Vector3<double>& v) {
    unsigned char b[sizeof(double) * 3];
    std::memcpy(b, v.data(), sizeof b);
    for (unsigned char c : b) h = (h ^ c) * 1099511628211u;
  };
  for (int k = 0; k < 20000; ++k) {
    // No product meets a sum here either: the input must not differ between the builds.
    const dipole::Vector3<double> B(3e-5 * (k % 7), 1e-9 * k, 1.234567e-5);
    mix(m.unquantised_S(B, run.drift()));
    mix(run.next(B));
  }
  std::printf("%016llx\n", static_cast<unsigned long long>(h));
  return 0;
}
