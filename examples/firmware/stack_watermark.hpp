// The stack's high-water mark on the firmware's one stack (mps2-an386.ld's __stack_bottom to
// __stack_top): the stack below the current frame is painted, and after a run the deepest word
// no longer painted tells how deep it went. main.cpp and tick.cpp's simulated robot use it.
#pragma once

#include <cstdint>

extern "C" std::uint32_t __stack_bottom, __stack_top;

namespace firmware {

constexpr std::uint32_t kPaint = 0xC0FFEE11u;

inline std::uintptr_t stackPointer() {
  std::uintptr_t sp;
  __asm__ volatile("mov %0, sp" : "=r"(sp));
  return sp;
}

inline std::uintptr_t stackTop() { return reinterpret_cast<std::uintptr_t>(&__stack_top); }

/// Paints the stack from its bottom to 64 bytes below the caller's frame.
inline void paintStack() {
  auto* const end = reinterpret_cast<volatile std::uint32_t*>(stackPointer() - 64);
  for (auto* p = reinterpret_cast<volatile std::uint32_t*>(&__stack_bottom); p < end; ++p) *p = kPaint;
}

/// The bytes between `from` (an address on the stack, or its top) and the deepest word no longer
/// painted.
inline std::uint32_t stackUsed(std::uintptr_t from) {
  const std::uint32_t* p = &__stack_bottom;
  while (reinterpret_cast<std::uintptr_t>(p) < from && *p == kPaint) ++p;
  return static_cast<std::uint32_t>(from - reinterpret_cast<std::uintptr_t>(p));
}

}  // namespace firmware
