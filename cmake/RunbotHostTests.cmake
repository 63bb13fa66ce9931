# Host tests: one executable per unit, built on the tiny harness in tests/support
# (standard library only), registered in CTest with labels (unit, sim, fuzz, ...).
#
#   runbot_add_host_test(NAME core_fixed_point
#                        SOURCES test_fixed_point.cpp
#                        LIBS runbot_core
#                        LABELS unit
#                        [TIMEOUT seconds] [ARGS ...])
function(runbot_add_host_test)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS;ARGS" ${ARGN})
  if(NOT T_NAME OR NOT T_SOURCES)
    message(FATAL_ERROR "runbot_add_host_test needs NAME and SOURCES")
  endif()
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE runbot_check ${T_LIBS})
  runbot_strict_warnings(${T_NAME})
  add_test(NAME ${T_NAME} COMMAND ${T_NAME} ${T_ARGS})
  set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABELS}")
  if(T_TIMEOUT)
    set_tests_properties(${T_NAME} PROPERTIES TIMEOUT ${T_TIMEOUT})
  endif()
endfunction()
