# Gait metrics on synthetic traces (no simulator involved).
runbot_add_host_test(NAME unit_gait_metrics
  SOURCES test_gait_metrics.cpp
  LIBS runbot_gait
  LABELS unit)
