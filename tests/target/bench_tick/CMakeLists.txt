# bench-tick: instructions per controller tick in QEMU (-icount shift=0). Not a test:
#   cmake --build --preset stm32f405 --target bench-tick
runbot_add_target_program(NAME bench_tick SOURCES bench_tick.cpp LIBS runbot_core)
add_custom_target(bench-tick
  COMMAND ${RUNBOT_QEMU_RUN} --timeout 60 --icount $<TARGET_FILE:bench_tick>
  DEPENDS bench_tick
  USES_TERMINAL
  COMMENT "instructions per controller tick (QEMU -icount shift=0)")
