#!/usr/bin/env bash
# The Cortex-M4F firmware (examples/firmware) built, run in QEMU's mps2-an386 with instructions
# counted, checked against the host's build of the same loop, and measured: prints the table of
# docs/performance.md "On a microcontroller": flash and RAM of the board's image (tick.cpp) from
# arm-none-eabi-size and the frames, the instructions per control period (QEMU's -icount), the
# stack and the heap of each configuration measured by the square firmware (main.cpp).
# Installs the Arm toolchain, newlib and QEMU when missing (Debian, as root).
set -euo pipefail
cd "$(dirname "$0")/.."
export CCACHE_BASEDIR="$PWD"

packages=(gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm g++ cmake ninja-build
          libeigen3-dev)
source scripts/debian-packages.sh
install_missing_packages "${packages[@]}"

build=build/firmware-report
cmake -S examples/firmware -B "$build/arm" -G Ninja -DCMAKE_TOOLCHAIN_FILE="$PWD/cmake/toolchains/cortex-m4f.cmake" \
  -DCMAKE_BUILD_TYPE=None > /dev/null
cmake --build "$build/arm" > /dev/null
elf="$build/arm/square_firmware.elf"
mkdir -p "$build/host"
g++ -std=c++17 -O2 -ffp-contract=off -Iinclude -I/usr/include/eigen3 examples/firmware/host.cpp -o "$build/host/firmware_host"
# The test suite's check: QEMU runs the firmware, the host build compares.
cmake -DQEMU="$(command -v qemu-system-arm)" -DFIRMWARE="$elf" -DHOST="$build/host/firmware_host" \
  -DOUTPUT="$build/firmware.txt" -P examples/firmware/check.cmake

# The board's image (tick_firmware): flash and static RAM from its sections; its stack is main's
# frame (-fstack-usage) and below it the deeper of the construction and a period in the
# interrupt (the interrupt's frame, 104 bytes the core stacks with the FPU's registers, and the
# command's depth), both measured by the square firmware, which is built with the same options.
su="$build/arm/CMakeFiles/tick_firmware.dir/tick.cpp.su"
frame_of() { sed -n "s/.*:\(int main()\|void SysTick_Handler()\)\t\([0-9]*\)\t.*/\1 \2/p" "$su" | grep -F "$1" | awk '{print $NF}'; }
main_frame=$(frame_of "int main()")
isr_frame=$(frame_of "void SysTick_Handler()")
read -r text data bss _ < <(arm-none-eabi-size "$build/arm/tick_firmware.elf" | tail -n 1)
default=$(grep '^default: ' "$build/firmware.txt")
field() { sed -n "s/.* $1=\([0-9]*\).*/\1/p" <<< "$default"; }
heap=$(field heap_bytes)
construction=$(( $(field construction_stack_bytes) - $(field frame_bytes) ))
period=$(( isr_frame + 104 + $(field stack_bytes) ))
deeper=$(( construction > period ? construction : period ))
echo
echo "The default Controller<float> with the square reference, as a board's firmware runs it (tick_firmware, -Os):"
echo "flash (text + data): $((text + data)) bytes; RAM: $((data + bss + heap + main_frame + deeper)) bytes" \
  "(static $((data + bss)), heap $heap, stack $((main_frame + deeper)): main's frame $main_frame" \
  "and the construction's $construction or a period's $period below it)"
echo
echo "| configuration | instructions per period (mean) | (largest) | of a 1 kHz period at 168 MHz | stack per period [B] | heap [B] |"
echo "|---|---:|---:|---:|---:|---:|"
pattern='s/^\([a-z_+,]*\): .*instructions_mean=\([0-9]*\) instructions_max=\([0-9]*\) stack_bytes=\([0-9]*\)'
pattern+=' construction_stack_bytes=[0-9]* frame_bytes=[0-9]* heap_bytes=\([0-9]*\).*/\1 \2 \3 \4 \5/p'
sed -n "$pattern" "$build/firmware.txt" | while read -r name mean largest stack heap; do
  share=$(awk -v m="$mean" 'BEGIN { printf "%.1f %%", 100 * m / 168000 }')
  echo "| $name | $mean | $largest | $share | $stack | $heap |"
done
