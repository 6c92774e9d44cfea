# Cross-compiles for aarch64 Linux (a Raspberry Pi, a Jetson) with Debian's g++-aarch64-linux-gnu;
# the programs built run under qemu-user (qemu-aarch64), so that ctest runs the GoogleTest suite
# on this machine. scripts/aarch64.sh configures, builds and runs it.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)

set(UNICYCLE_SYSROOT /usr/aarch64-linux-gnu CACHE PATH "The aarch64 target's libraries and headers")
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64 -L ${UNICYCLE_SYSROOT})

# Libraries and headers from the target's tree only; CMake packages from both, for Eigen's
# (headers alone, the same on every architecture).
set(CMAKE_FIND_ROOT_PATH ${UNICYCLE_SYSROOT})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
