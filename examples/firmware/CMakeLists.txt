# The Cortex-M4F firmware (QEMU's mps2-an386): configure with the toolchain file
# cmake/toolchains/cortex-m4f.cmake, as scripts/firmware.sh and the test suite do.
cmake_minimum_required(VERSION 3.20)
project(unicycle_firmware C CXX)

set(UNICYCLE_EIGEN_INCLUDE_DIR /usr/include/eigen3 CACHE PATH "Eigen's headers")
set(UNICYCLE_INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../../include CACHE PATH "The library's headers")

# Firmware's options: no exceptions or RTTI (the library then calls the problem handler), the
# geometric law alone (UNICYCLE_NO_BASELINES: the baselines' code is not linked), each function
# and object in a section of its own for the linker to drop what is not called, the library's
# rule of no fused multiply-add, and -Os, as firmware is built.
function(unicycle_firmware name)
  add_executable(${name} ${ARGN})
  set_target_properties(${name} PROPERTIES SUFFIX .elf)
  target_include_directories(${name} SYSTEM PRIVATE ${UNICYCLE_EIGEN_INCLUDE_DIR})
  target_include_directories(${name} PRIVATE ${UNICYCLE_INCLUDE_DIR})
  target_compile_features(${name} PRIVATE cxx_std_17)
  target_compile_options(${name} PRIVATE -Os -fno-exceptions -fno-rtti -ffunction-sections -fdata-sections
                                         -ffp-contract=off -Wall -Wextra -Wno-array-bounds)
  target_compile_definitions(${name} PRIVATE NDEBUG EIGEN_NO_DEBUG UNICYCLE_NO_BASELINES UNICYCLE_COMPACT_EXPONENTIAL)
  target_link_options(${name} PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/mps2-an386.ld -nostartfiles --specs=nano.specs
                      -Wl,--gc-sections -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/${name}.map)
endfunction()

# The measuring firmware: the eight configurations against the plant, printed through
# semihosting (QEMU).
unicycle_firmware(square_firmware main.cpp startup.cpp)
target_compile_definitions(square_firmware PRIVATE FIRMWARE_SEMIHOSTING)
target_link_options(square_firmware PRIVATE --specs=rdimon.specs)

# The Controller as a board's firmware runs it, in the timer's interrupt: its size is the
# library's cost in flash.
unicycle_firmware(tick_firmware tick.cpp startup.cpp)
target_link_options(tick_firmware PRIVATE --specs=nosys.specs)

# The same program with a simulated robot (FIRMWARE_SIMULATED_ROBOT), run in QEMU by the check:
# its final error against the host's, and the heap and stack it takes.
unicycle_firmware(tick_robot tick.cpp startup.cpp)
target_compile_definitions(tick_robot PRIVATE FIRMWARE_SIMULATED_ROBOT FIRMWARE_SEMIHOSTING)
target_link_options(tick_robot PRIVATE --specs=rdimon.specs)
