#!/usr/bin/env bash
# The Cortex-M4F firmware (examples/firmware) built, run in QEMU's mps2-an386 with instructions
# counted, checked against the host's build of the same loop, and measured: prints the table of
# docs/performance.md "On a microcontroller": flash of the board's image (tick.cpp) from
# arm-none-eabi-size and its RAM as its run with a simulated robot measures it, and the
# instructions per control period (QEMU's -icount), stack and heap of each configuration
# measured by the square firmware (main.cpp).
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
cmake -DQEMU="$(command -v qemu-system-arm)" -DFIRMWARE="$elf" -DTICK="$build/arm/tick_robot.elf" \
  -DHOST="$build/host/firmware_host" -DOUTPUT="$build/firmware.txt" -P examples/firmware/check.cmake

# The board's image (tick_firmware): flash and static RAM from its sections; its heap and stack
# as the same program with the simulated robot measures them (tick_robot: the robot stepped in
# main's loop, below main's frame, so its stack is a bound for the board's).
read -r text data bss _ < <(arm-none-eabi-size "$build/arm/tick_firmware.elf" | tail -n 1)
tick=$(grep '^tick: ' "$build/firmware.txt")
heap=$(sed -n 's/.* heap_bytes=\([0-9]*\).*/\1/p' <<< "$tick")
stack=$(sed -n 's/.* stack_bytes=\([0-9]*\).*/\1/p' <<< "$tick")
echo
echo "The default Controller<float> with the square reference, as a board's firmware runs it (tick_firmware, -Os):"
echo "flash (text + data): $((text + data)) bytes; RAM: at most $((data + bss + heap + stack)) bytes" \
  "(static $((data + bss)), heap $heap, stack $stack)"
echo
echo "| configuration | instructions per period (mean) | (largest) | of a 1 kHz period at 168 MHz | stack per period [B] | heap [B] |"
echo "|---|---:|---:|---:|---:|---:|"
pattern='s/^\([a-z_+,]*\): .*instructions_mean=\([0-9]*\) instructions_max=\([0-9]*\) stack_bytes=\([0-9]*\)'
pattern+=' construction_stack_bytes=[0-9]* frame_bytes=[0-9]* heap_bytes=\([0-9]*\).*/\1 \2 \3 \4 \5/p'
sed -n "$pattern" "$build/firmware.txt" | while read -r name mean largest stack heap; do
  share=$(awk -v m="$mean" 'BEGIN { printf "%.1f %%", 100 * m / 168000 }')
  echo "| $name | $mean | $largest | $share | $stack | $heap |"
done
