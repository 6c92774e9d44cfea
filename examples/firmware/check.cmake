# The test of the firmware: runs it in QEMU (mps2-an386, instructions counted), and the board's
# program with a simulated robot, then the host's build of the same loop compares their results
# (firmware_host --compare): each configuration's final tracking error, and the board program's
# against the default's, within 1e-5 m.
# cmake -DQEMU=... -DFIRMWARE=square_firmware.elf -DTICK=tick_robot.elf -DHOST=firmware_host
#       -DOUTPUT=firmware.txt -P check.cmake

# Runs `elf` in QEMU with instructions counted; its output into `out`, fails on a non-zero exit.
function(run_in_qemu elf what out)
  execute_process(
    COMMAND ${QEMU} -M mps2-an386 -nographic -semihosting -icount shift=0,align=off,sleep=off -kernel ${elf}
    OUTPUT_VARIABLE printed RESULT_VARIABLE status TIMEOUT 600)
  message("${printed}")
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${what} exited with ${status}")
  endif()
  set(${out} "${printed}" PARENT_SCOPE)
endfunction()

run_in_qemu(${FIRMWARE} "the firmware" firmware)
# The board's program with the simulated robot: its line joins the firmware's, and the host
# compares it with the default's.
run_in_qemu(${TICK} "the board's program" tick)
file(WRITE ${OUTPUT} "${firmware}${tick}")
execute_process(COMMAND ${HOST} --compare ${OUTPUT} RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the firmware's results differ from the host's")
endif()
