# The test of the firmware: runs it in QEMU (mps2-an386, instructions counted), then the host's
# build of the same loop compares its results (firmware_host --compare): each configuration's
# final tracking error within 1e-5 m.
# cmake -DQEMU=... -DFIRMWARE=square_firmware.elf -DHOST=firmware_host -DOUTPUT=firmware.txt -P check.cmake
execute_process(
  COMMAND ${QEMU} -M mps2-an386 -nographic -semihosting -icount shift=0,align=off,sleep=off -kernel ${FIRMWARE}
  OUTPUT_FILE ${OUTPUT} RESULT_VARIABLE status TIMEOUT 600)
file(READ ${OUTPUT} printed)
message("${printed}")
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the firmware exited with ${status}")
endif()
execute_process(COMMAND ${HOST} --compare ${OUTPUT} RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the firmware's results differ from the host's")
endif()
