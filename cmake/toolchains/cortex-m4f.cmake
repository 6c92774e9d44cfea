# Cross-compiles bare-metal firmware for a Cortex-M4 with its single-precision FPU (hard float)
# with Debian's gcc-arm-none-eabi and newlib; examples/firmware is built with it.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)  # no start-up code to link a test program with

set(UNICYCLE_CORTEX_M4F_FLAGS "-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16")
set(CMAKE_C_FLAGS_INIT "${UNICYCLE_CORTEX_M4F_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT "${UNICYCLE_CORTEX_M4F_FLAGS}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${UNICYCLE_CORTEX_M4F_FLAGS}")
