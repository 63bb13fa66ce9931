# Each scenario of issue 4 item 6 as a test with an assertion on its outcome (label sim).
runbot_add_host_test(NAME sim_scenarios
  SOURCES test_scenarios.cpp
  LIBS runbot_scenarios
  LABELS sim
  TIMEOUT 300)
