# The test of the firmware: runs it in QEMU (mps2-an386, instructions counted), and the board's
# program with a simulated robot, then the host's build of the same loop compares their results
# (firmware_host --compare): each configuration's final tracking error, and the board program's
# against the default's, within 1e-5 m.
# cmake -DQEMU=... -DFIRMWARE=square_firmware.elf -DTICK=tick_robot.elf -DHOST=firmware_host
#       -DOUTPUT=firmware.txt -P check.cmake
execute_process(
  COMMAND ${QEMU} -M mps2-an386 -nographic -semihosting -icount shift=0,align=off,sleep=off -kernel ${FIRMWARE}
  OUTPUT_FILE ${OUTPUT} RESULT_VARIABLE status TIMEOUT 600)
file(READ ${OUTPUT} printed)
message("${printed}")
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the firmware exited with ${status}")
endif()
# The board's program with the simulated robot (tick_robot.elf): its line joins the output, and
# the host compares it with the default's.
execute_process(
  COMMAND ${QEMU} -M mps2-an386 -nographic -semihosting -icount shift=0,align=off,sleep=off -kernel ${TICK}
  OUTPUT_VARIABLE tick RESULT_VARIABLE status TIMEOUT 600)
message("${tick}")
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the board's program exited with ${status}")
endif()
file(APPEND ${OUTPUT} "${tick}")
execute_process(COMMAND ${HOST} --compare ${OUTPUT} RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the firmware's results differ from the host's")
endif()
