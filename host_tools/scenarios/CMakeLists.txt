# runbot_scenarios: named scenario presets (flat, speed change, obstacle, slopes, push) that
# build a sim::SimConfig, and the judgement of a finished run against the scenario's aim.
add_library(runbot_scenarios STATIC
  scenarios.cpp
  scenario_outcome.cpp
  sim_options.cpp)
target_include_directories(runbot_scenarios PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(runbot_scenarios PUBLIC runbot_sim runbot_gait runbot_core)
runbot_strict_warnings(runbot_scenarios)
set_property(GLOBAL APPEND PROPERTY RUNBOT_HOST_TOOL_LIBS runbot_scenarios)
