#pragma once
// The two Arm semihosting calls the program needs (Arm "Semihosting for AArch32 and AArch64",
// version 2.0: operation number in r0, argument in r1, then BKPT 0xAB on M-profile): write a
// NUL-terminated string to the debugger's console, and stop with a status. QEMU implements
// them with -semihosting-config enable=on,target=native; SYS_EXIT's reason
// ADP_Stopped_ApplicationExit becomes exit status 0, any other reason status 1.
#include <cstdint>

namespace embedded {

inline std::uint32_t semihost(std::uint32_t op, const void* arg) noexcept {
  register std::uint32_t r0 asm("r0") = op;
  register const void* r1 asm("r1") = arg;
  asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

inline constexpr std::uint32_t sys_write0 = 0x04;
inline constexpr std::uint32_t sys_exit = 0x18;
inline constexpr std::uint32_t adp_stopped_application_exit = 0x20026;
inline constexpr std::uint32_t adp_stopped_run_time_error = 0x20023;

inline void write0(const char* s) noexcept { semihost(sys_write0, s); }

[[noreturn]] inline void exit_program(bool success) noexcept {
  const std::uintptr_t reason = success ? adp_stopped_application_exit : adp_stopped_run_time_error;
  semihost(sys_exit, reinterpret_cast<const void*>(reason));
  for (;;) {
  }
}

}  // namespace embedded
