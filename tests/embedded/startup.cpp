// Reset and fault handlers and the vector table of the bare-metal test program (Armv7-M
// Architecture Reference Manual, B1.5: the table's first word is the initial stack pointer,
// the second the reset handler). No C library start-up code runs: reset_handler copies .data,
// clears .bss, enables the FPU, refuses static initialisers and calls embedded_main().
#include <cstdint>

#include "semihosting.hpp"

extern "C" {
extern std::uint32_t __data_start[], __data_end[], __data_load[], __bss_start[], __bss_end[];
extern void (*__init_array_start[])(), (*__init_array_end[])();
extern std::uint32_t __stack_top[];
int embedded_main();
[[noreturn]] void reset_handler();
[[noreturn]] void fault_handler();
}

namespace {

// CPACR (Armv7-M ARM, B3.2.20): full access to coprocessors 10 and 11, the FPU.
volatile std::uint32_t& cpacr = *reinterpret_cast<volatile std::uint32_t*>(0xE000ED88u);

}  // namespace

extern "C" [[noreturn]] void fault_handler() {
  embedded::write0("FAULT: the program took a processor fault\n");
  embedded::exit_program(false);
}

extern "C" [[noreturn]] void reset_handler() {
  for (std::uint32_t *s = __data_load, *d = __data_start; d < __data_end;) *d++ = *s++;
  for (std::uint32_t* d = __bss_start; d < __bss_end;) *d++ = 0;
  cpacr = cpacr | (0xFu << 20);
  asm volatile("dsb\n\tisb" ::: "memory");
  if (static_cast<void (**)()>(__init_array_start) != static_cast<void (**)()>(__init_array_end)) {
    // The library promises no static initialisers; a C++ start-up would run them here.
    embedded::write0("FAIL: the image has static initialisers (.init_array is not empty)\n");
    embedded::exit_program(false);
  }
  embedded::exit_program(embedded_main() == 0);
}

// Initial stack pointer, reset, NMI, HardFault, MemManage, BusFault, UsageFault.
extern "C" __attribute__((section(".vectors"), used))
const void* const vector_table[] = {__stack_top,
                                    reinterpret_cast<const void*>(&reset_handler),
                                    reinterpret_cast<const void*>(&fault_handler),
                                    reinterpret_cast<const void*>(&fault_handler),
                                    reinterpret_cast<const void*>(&fault_handler),
                                    reinterpret_cast<const void*>(&fault_handler),
                                    reinterpret_cast<const void*>(&fault_handler)};
