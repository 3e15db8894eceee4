# cmake -DQEMU=qemu-system-arm -DELF=<firmware_loop.elf> -DWORK=<folder> -P run_firmware_loop.cmake
# Runs examples/firmware_loop on QEMU's mps2-an386 (Cortex-M4F) with semihosting: the program
# exits with success only when it flew its vehicle model to the reference with every motor
# command finite and within [0, 1]; its report (one line per 250 updates, then a summary) is
# printed.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND ${QEMU} -M mps2-an386 -nographic -monitor none -serial none
                        -chardev file,id=semihosting,path=${WORK}/output.txt
                        -semihosting-config enable=on,target=native,chardev=semihosting -kernel ${ELF}
                OUTPUT_FILE ${WORK}/qemu_stdout.txt ERROR_FILE ${WORK}/qemu_stderr.txt
                TIMEOUT 120 RESULT_VARIABLE rc)
file(READ ${WORK}/output.txt out)
message("${out}")
if(NOT rc EQUAL 0)
  file(READ ${WORK}/qemu_stderr.txt err)
  message(FATAL_ERROR "firmware_loop on qemu-system-arm mps2-an386 failed (${rc}):\n${err}")
endif()
if(NOT out MATCHES "PASS")
  message(FATAL_ERROR "firmware_loop did not report PASS")
endif()
