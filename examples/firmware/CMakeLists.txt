# The Cortex-M4F firmware (QEMU's mps2-an386): configure with the toolchain file
# cmake/toolchains/cortex-m4f.cmake, as scripts/firmware.sh and the test suite do.
cmake_minimum_required(VERSION 3.20)
project(unicycle_firmware C CXX)

set(UNICYCLE_EIGEN_INCLUDE_DIR /usr/include/eigen3 CACHE PATH "Eigen's headers")
set(UNICYCLE_INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../../include CACHE PATH "The library's headers")

add_executable(square_firmware main.cpp startup.cpp)
set_target_properties(square_firmware PROPERTIES SUFFIX .elf)
target_include_directories(square_firmware SYSTEM PRIVATE ${UNICYCLE_EIGEN_INCLUDE_DIR})
target_include_directories(square_firmware PRIVATE ${UNICYCLE_INCLUDE_DIR})
target_compile_features(square_firmware PRIVATE cxx_std_17)
# Firmware's options: no exceptions or RTTI (the library then calls the problem handler), each
# function and object in a section of its own for the linker to drop what is not called, and the
# library's rule of no fused multiply-add.
target_compile_options(square_firmware PRIVATE -O2 -fno-exceptions -fno-rtti -ffunction-sections -fdata-sections
                                               -ffp-contract=off -Wall -Wextra -Wno-array-bounds)
target_compile_definitions(square_firmware PRIVATE NDEBUG EIGEN_NO_DEBUG)
target_link_options(square_firmware PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/mps2-an386.ld -nostartfiles
                    --specs=nano.specs --specs=rdimon.specs -Wl,--gc-sections
                    -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/square_firmware.map)
