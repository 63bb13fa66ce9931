# On-target test programs: built for the STM32F405, run in QEMU (netduinoplus2) by
# scripts/qemu-run.sh, which ends with the program's semihosting exit status.
#
#   runbot_add_target_program(NAME bench_tick SOURCES bench.cpp LIBS runbot_core)
#       an ELF with the test runtime's main() (the program defines target_test_main())
#   runbot_add_target_test(NAME target_core_golden SOURCES t.cpp LIBS runbot_core
#                          [TIMEOUT s] [QEMU_ARGS ...])
#       the same, registered in CTest with label "target"
set(RUNBOT_QEMU_RUN ${CMAKE_SOURCE_DIR}/scripts/qemu-run.sh CACHE INTERNAL "")

function(runbot_add_target_program)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE runbot_target_test_runtime ${T_LIBS})
  runbot_firmware_rules(${T_NAME})
  runbot_link_for_board(${T_NAME})
endfunction()

function(runbot_add_target_test)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;LIBS;QEMU_ARGS" ${ARGN})
  runbot_add_target_program(NAME ${T_NAME} SOURCES ${T_SOURCES} LIBS ${T_LIBS})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 60)
  endif()
  add_test(NAME ${T_NAME}
    COMMAND ${RUNBOT_QEMU_RUN} --timeout ${T_TIMEOUT} $<TARGET_FILE:${T_NAME}> ${T_QEMU_ARGS})
  set_tests_properties(${T_NAME} PROPERTIES LABELS "target" TIMEOUT ${T_TIMEOUT}
    SKIP_RETURN_CODE 77)
endfunction()
