# On-target tests of the drivers in QEMU (netduinoplus2): what the emulator models.
runbot_add_target_test(NAME target_drivers_board
  SOURCES test_board_drivers.cpp
  LIBS runbot_drivers_board
  TIMEOUT 30)
runbot_add_target_test(NAME target_drivers_control_tick
  SOURCES test_control_tick.cpp
  LIBS runbot_drivers_board runbot_core
  TIMEOUT 30)

# UART both ways while the control tick runs: run_uart_echo.sh feeds the pattern into
# USART1 once the program is ready and checks the echo (check_uart_echo.cmake).
set(uart_in ${CMAKE_CURRENT_BINARY_DIR}/uart_in.txt)
set(line "RunBot-UART-0123456789-abcdefghijklmnopqrstuvwxyz\n")  # = uart_pattern::kLine
string(REPEAT "${line}" 80 pattern)                             # kLines
file(WRITE ${uart_in} "${pattern}#")
runbot_add_target_program(NAME target_drivers_uart_both_ways
  SOURCES test_uart_both_ways.cpp
  LIBS runbot_drivers_board)
target_include_directories(target_drivers_uart_both_ways PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME target_drivers_uart_both_ways
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_uart_echo.sh ${RUNBOT_QEMU_RUN}
          $<TARGET_FILE:target_drivers_uart_both_ways> ${uart_in} ${CMAKE_CURRENT_BINARY_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/check_uart_echo.cmake)
set_tests_properties(target_drivers_uart_both_ways PROPERTIES LABELS "target" TIMEOUT 60
  SKIP_RETURN_CODE 77)

# Benchmark, not a test: scripts/qemu-run.sh --icount <build>/tests/target/drivers/bench_drivers.elf
runbot_add_target_program(NAME bench_drivers
  SOURCES bench_drivers.cpp
  LIBS runbot_drivers_board)
