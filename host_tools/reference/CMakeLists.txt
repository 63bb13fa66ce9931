# Float (double) reference of the reflexive controller, written straight from the thesis's
# equations (no fixed point, no network tables): the oracle for the core's tests and a
# drop-in comparison model for the simulator.
add_library(runbot_reference STATIC reference_controller.cpp replay.cpp)
target_include_directories(runbot_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(runbot_reference PUBLIC runbot_core)
runbot_strict_warnings(runbot_reference)
set_property(GLOBAL APPEND PROPERTY RUNBOT_HOST_TOOL_LIBS runbot_reference)
