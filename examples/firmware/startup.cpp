// Start-up for a Cortex-M4F without an operating system: the vector table, the FPU switched
// on, .data copied and .bss cleared, then main(). With FIRMWARE_SEMIHOSTING (the measuring
// firmware, main.cpp) semihosting is opened first, a fault is printed, and main's return value
// leaves through semihosting's exit (QEMU's exit status); without it (tick.cpp, as on a board)
// a fault stops the core at a breakpoint.
#include <cstdint>
#include <cstdio>
#include <cstdlib>

extern "C" {
extern std::uint32_t __data_load, __data_start, __data_end, __bss_start, __bss_end, __stack_top;
int main();
void __libc_init_array();
void initialise_monitor_handles();
// newlib's __libc_init_array calls these; the C++ constructors are in .init_array.
void _init() {}
void _fini() {}

[[noreturn]] void Reset_Handler() {
  // CP10 and CP11 (the FPU) full access, before any floating-point instruction (ARMv7-M CPACR).
  *reinterpret_cast<volatile std::uint32_t*>(0xE000ED88) |= 0xFu << 20;
  __asm__ volatile("dsb\n isb" ::: "memory");
  for (std::uint32_t *from = &__data_load, *to = &__data_start; to < &__data_end;) *to++ = *from++;
  for (std::uint32_t* p = &__bss_start; p < &__bss_end;) *p++ = 0;
#ifdef FIRMWARE_SEMIHOSTING
  initialise_monitor_handles();
#endif
  __libc_init_array();
  std::exit(main());
}

#ifdef FIRMWARE_SEMIHOSTING
/// A fault: the fault status registers, the faulting instruction's address and r0-r3, then
/// exit 99 (the frame the core stacked: r0-r3, r12, lr, pc, xPSR).
[[noreturn]] void reportFault(const std::uint32_t* frame) {
  const auto reg = [](std::uint32_t address) {
    return static_cast<unsigned long>(*reinterpret_cast<volatile std::uint32_t*>(address));
  };
  const auto at = [frame](int i) { return static_cast<unsigned long>(frame[i]); };
  std::printf("fault: CFSR %08lx HFSR %08lx at pc %08lx (lr %08lx; r0-r3 %08lx %08lx %08lx %08lx)\n", reg(0xE000ED28),
              reg(0xE000ED2C), at(6), at(5), at(0), at(1), at(2), at(3));
  std::_Exit(99);
}
#else
/// A fault: the core stops at a breakpoint, the stacked frame (r0-r3, r12, lr, pc, xPSR) in r0
/// for the debugger.
[[noreturn]] void reportFault(const std::uint32_t* frame) {
  __asm__ volatile("bkpt #0" : : "r"(frame));
  for (;;) {
  }
}
#endif

/// Passes the stacked exception frame (on the main stack: there is no other) to reportFault.
[[noreturn]] __attribute__((naked)) void Fault_Handler() { __asm__ volatile("mrs r0, msp\n b reportFault"); }

/// The timer's interrupt: a fault unless the firmware defines its own (tick.cpp).
__attribute__((weak, naked)) void SysTick_Handler() { __asm__ volatile("b Fault_Handler"); }
}

// The initial stack pointer, then the handlers of the reset, the faults and SysTick.
__attribute__((section(".isr_vector"), used)) const void* const kVectors[16] = {
    &__stack_top,
    reinterpret_cast<const void*>(Reset_Handler),
    reinterpret_cast<const void*>(Fault_Handler),  // NMI
    reinterpret_cast<const void*>(Fault_Handler),  // HardFault
    reinterpret_cast<const void*>(Fault_Handler),  // MemManage
    reinterpret_cast<const void*>(Fault_Handler),  // BusFault
    reinterpret_cast<const void*>(Fault_Handler),  // UsageFault
    nullptr,
    nullptr,
    nullptr,
    nullptr,
    reinterpret_cast<const void*>(Fault_Handler),  // SVCall
    reinterpret_cast<const void*>(Fault_Handler),  // DebugMonitor
    nullptr,
    reinterpret_cast<const void*>(Fault_Handler),  // PendSV
    reinterpret_cast<const void*>(SysTick_Handler),
};
