# The option parser and scenario builder of `runbot sim` (no simulation run).
runbot_add_host_test(NAME unit_sim_options
  SOURCES test_sim_options.cpp
  LIBS runbot_scenarios
  LABELS unit)

# `runbot sim` end to end: runs the built executable (usage errors, --json keys, files).
runbot_add_host_test(NAME sim_cli
  SOURCES test_cmd_sim.cpp
  LABELS sim
  TIMEOUT 120)
target_compile_definitions(sim_cli PRIVATE
  RUNBOT_EXE="$<TARGET_FILE:runbot>"
  RUNBOT_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(sim_cli runbot)
