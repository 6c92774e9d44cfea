#!/usr/bin/env bash
# The Cortex-M4F firmware (examples/firmware) built, run in QEMU's mps2-an386 with instructions
# counted, checked against the host's build of the same loop, and measured: prints the table of
# docs/performance.md "On a microcontroller" (flash and RAM from arm-none-eabi-size and the
# firmware's own measurements of stack and heap, instructions per control period from -icount).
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

read -r text data bss _ < <(arm-none-eabi-size "$elf" | tail -n 1)
controller=$(sed -n 's/^sizeof(Controller<float>): \([0-9]*\) bytes$/\1/p' "$build/firmware.txt")
echo
echo "flash (text + data): $((text + data)) bytes; static RAM (data + bss): $((data + bss)) bytes;" \
  "the Controller<float> object: $controller bytes"
echo
echo "| configuration | instructions per period (mean) | (largest) | stack per period [B] | heap [B] |" \
  "RAM: static + heap + Controller + stack per period [B] | stack at construction [B] |"
echo "|---|---:|---:|---:|---:|---:|---:|"
pattern='s/^\([a-z_+,]*\): .*instructions_mean=\([0-9]*\) instructions_max=\([0-9]*\) stack_bytes=\([0-9]*\)'
pattern+=' construction_stack_bytes=\([0-9]*\) frame_bytes=[0-9]* heap_bytes=\([0-9]*\).*/\1 \2 \3 \4 \5 \6/p'
sed -n "$pattern" "$build/firmware.txt" | while read -r name mean largest stack construction heap; do
  echo "| $name | $mean | $largest | $stack | $heap | $((data + bss + heap + controller + stack)) | $construction |"
done
