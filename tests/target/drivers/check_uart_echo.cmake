# Last step of run_uart_echo.sh: the echo of the whole input pattern
# must be in QEMU's USART1 output file, between the begin and end markers.
file(READ "${OUT}" out)
file(READ "${IN}" in)
string(REGEX REPLACE "#$" "" pattern "${in}")
string(FIND "${out}" "UART-ECHO-BEGIN\n${pattern}UART-ECHO-END" at)
if(at EQUAL -1)
  string(LENGTH "${out}" n)
  message(FATAL_ERROR "echo of the ${IN} pattern not found in ${OUT} (${n} bytes)")
endif()
message(STATUS "echo found whole at offset ${at}")
