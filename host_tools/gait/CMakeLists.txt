# runbot_gait: gait metrics computed from a sim::Trace only (no dependency on the plant).
add_library(runbot_gait STATIC
  heel_strikes.cpp
  gait_metrics.cpp
  trace_csv.cpp)
# Include root host_tools/: #include "gait/gait_metrics.hpp", "sim/trace.hpp".
target_include_directories(runbot_gait PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
runbot_strict_warnings(runbot_gait)
set_property(GLOBAL APPEND PROPERTY RUNBOT_HOST_TOOL_LIBS runbot_gait)
