add_executable(square_scenario square_scenario.cpp)
target_link_libraries(square_scenario PRIVATE unicycle::unicycle)
# The guide's real-time loop (docs/guide/realtime-loop.md includes it); its test runs it.
add_executable(realtime_loop realtime_loop.cpp)
target_link_libraries(realtime_loop PRIVATE unicycle::unicycle)
if(UNICYCLE_BUILD_TESTS)
  add_test(NAME guide_realtime_loop COMMAND realtime_loop)
endif()

# The Cortex-M4F firmware (examples/firmware), built with the Arm toolchain when the machine has
# it, and its loop built for this machine (firmware_host), which checks the firmware's results
# run in QEMU.
find_program(UNICYCLE_ARM_CXX arm-none-eabi-g++)
find_program(UNICYCLE_QEMU_ARM qemu-system-arm)
set(firmware_default OFF)
if(UNICYCLE_ARM_CXX AND NOT CMAKE_CROSSCOMPILING)
  set(firmware_default ON)
endif()
option(UNICYCLE_BUILD_FIRMWARE "Build the Cortex-M4F firmware example (needs gcc-arm-none-eabi)" ${firmware_default})
if(UNICYCLE_BUILD_FIRMWARE)
  add_executable(firmware_host firmware/host.cpp)
  target_link_libraries(firmware_host PRIVATE unicycle::unicycle)
  include(ExternalProject)
  if(POLICY CMP0225)  # the firmware is not installed; its prefix is ExternalProject's
    cmake_policy(SET CMP0225 NEW)
  endif()
  set(firmware_dir ${CMAKE_CURRENT_BINARY_DIR}/firmware)
  ExternalProject_Add(firmware
    SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/firmware
    BINARY_DIR ${firmware_dir}
    CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/toolchains/cortex-m4f.cmake -DCMAKE_BUILD_TYPE=None
               -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
               -DUNICYCLE_EIGEN_INCLUDE_DIR=${EIGEN3_INCLUDE_DIR}
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    BUILD_BYPRODUCTS ${firmware_dir}/square_firmware.elf ${firmware_dir}/tick_firmware.elf ${firmware_dir}/tick_robot.elf)
  if(UNICYCLE_BUILD_TESTS AND UNICYCLE_QEMU_ARM)
    add_test(NAME firmware_matches_host
      COMMAND ${CMAKE_COMMAND} -DQEMU=${UNICYCLE_QEMU_ARM} -DFIRMWARE=${firmware_dir}/square_firmware.elf
              -DTICK=${firmware_dir}/tick_robot.elf
              -DHOST=$<TARGET_FILE:firmware_host> -DOUTPUT=${firmware_dir}/firmware.txt
              -P ${CMAKE_CURRENT_SOURCE_DIR}/firmware/check.cmake)
  endif()
endif()
