// The firmware: the paper's square closed loop on a Cortex-M4F (QEMU's mps2-an386), for each
// configuration of square_loop.hpp. Prints through semihosting, one line per configuration:
// the tracking error at the end (in nanometres and as the float's bits), the instructions per
// control period (QEMU's -icount makes its timer count instructions), the stack and the heap.
#include <malloc.h>

#include <cstdint>
#include <cstdio>
#include <cstring>

#include "square_loop.hpp"
#include "stack_watermark.hpp"

namespace {

// The CMSDK APB timer 0 of the MPS2 (a 32-bit down-counter at the peripheral clock).
volatile std::uint32_t* const kTimerControl = reinterpret_cast<volatile std::uint32_t*>(0x40000000);
volatile std::uint32_t* const kTimerValue = reinterpret_cast<volatile std::uint32_t*>(0x40000004);
volatile std::uint32_t* const kTimerReload = reinterpret_cast<volatile std::uint32_t*>(0x40000008);

std::uint32_t ticks() { return *kTimerValue; }

/// Instructions per timer tick, measured on a loop of known length (2 instructions a turn).
double instructionsPerTick() {
  constexpr std::uint32_t kTurns = 1000000;
  const std::uint32_t start = ticks();
  std::uint32_t n = kTurns;
  __asm__ volatile("1: subs %0, %0, #1\n bne 1b" : "+r"(n) : : "cc");
  const std::uint32_t elapsed = start - ticks();
  return 2.0 * kTurns / elapsed;
}

using firmware::paintStack;
using firmware::stackPointer;
using firmware::stackTop;
using firmware::stackUsed;

/// Counts the timer's ticks between begin() and end(): the total and the largest. At the first
/// begin() it takes the stack's high-water mark of the construction (from the stack's top: the
/// program's frame included) and paints the stack below the loop's frame again, so that after
/// the run stackUsed(loop_sp) is what the periods took.
struct Probe {
  std::uint32_t started = 0;
  std::uint64_t total = 0;
  std::uint32_t largest = 0;
  std::uint32_t construction_stack = 0;
  std::uintptr_t loop_sp = 0;
  void begin() {
    if (loop_sp == 0) {
      construction_stack = stackUsed(stackTop());
      loop_sp = stackPointer();
      paintStack();
    }
    started = ticks();
  }
  void end() {
    const std::uint32_t elapsed = started - ticks();
    total += elapsed;
    if (elapsed > largest) largest = elapsed;
  }
};

void reportAndStop(const unicycle::Problem& problem) {
  std::printf("problem: %s\n", problem.fieldName().data());
  std::exit(2);
}

}  // namespace

int main() {
  unicycle::setProblemHandler(reportAndStop);
  *kTimerReload = 0xFFFFFFFFu;
  *kTimerValue = 0xFFFFFFFFu;
  *kTimerControl = 1;  // enable
  const double per_tick = instructionsPerTick();
  std::printf("unicycle firmware: the paper's square, %d s per configuration\n", int(firmware::kDuration));
  std::printf("instructions per timer tick: %ld/1000\n", long(per_tick * 1000 + 0.5));
  std::printf("sizeof(Controller<float>): %lu bytes\n",
              static_cast<unsigned long>(sizeof(unicycle::Controller<float>)));
  int failed = 0;
  for (std::size_t i = 0; i < firmware::kSettings; ++i) {
    const firmware::Setting setting = firmware::setting(i);
    paintStack();
    Probe probe;
    const firmware::Result r = firmware::runSquare(setting.config, probe);
    std::uint32_t bits;
    std::memcpy(&bits, &r.final_error, sizeof bits);
    const struct mallinfo heap = mallinfo();
    std::printf(
        "%s: final_error_nm=%ld final_error_bits=%08lx worst_error_nm=%ld periods=%ld faults=%ld "
        "instructions_mean=%ld instructions_max=%ld stack_bytes=%lu construction_stack_bytes=%lu frame_bytes=%lu "
        "heap_bytes=%lu\n",
        setting.name, long(r.final_error * 1e9f), static_cast<unsigned long>(bits), long(r.worst_error * 1e9f),
        r.periods, r.faults, long(double(probe.total) * per_tick / double(r.periods) + 0.5),
        long(probe.largest * per_tick + 0.5), static_cast<unsigned long>(stackUsed(probe.loop_sp)),
        static_cast<unsigned long>(probe.construction_stack), static_cast<unsigned long>(stackTop() - probe.loop_sp),
        static_cast<unsigned long>(heap.arena));
    failed += r.faults != 0;
  }
  return failed;
}
