# The `runbot` executable: main.cpp + the command table + every cmd_*.cpp + the helpers the
# device commands share, linked against every host_tools library that registered itself in
# RUNBOT_HOST_TOOL_LIBS (set_property(GLOBAL APPEND PROPERTY RUNBOT_HOST_TOOL_LIBS <lib>) in its CMakeLists.txt).
file(GLOB _cmd_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_library(runbot_cli_commands STATIC commands.cpp ${_cmd_sources}
  command_args.cpp value_format.cpp device_session.cpp telemetry_stream.cpp ctrl_c.cpp)
target_include_directories(runbot_cli_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
get_property(_libs GLOBAL PROPERTY RUNBOT_HOST_TOOL_LIBS)
target_link_libraries(runbot_cli_commands PUBLIC runbot_core runbot_protocol ${_libs})
runbot_strict_warnings(runbot_cli_commands)

add_executable(runbot main.cpp)
# build/host/runbot: the path the README and the scripts use.
set_target_properties(runbot PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(runbot PRIVATE runbot_cli_commands)
runbot_strict_warnings(runbot)
