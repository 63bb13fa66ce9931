runbot_add_target_test(NAME target_control_tick SOURCES test_control_tick.cpp TIMEOUT 30)
runbot_add_target_test(NAME target_reset_cause SOURCES test_reset_cause.cpp TIMEOUT 30)
