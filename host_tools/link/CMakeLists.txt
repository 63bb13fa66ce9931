# runbot_link: the host end of the serial protocol: serial port / pty / tcp transport,
# request-reply client with timeouts and retries, telemetry reception with gap counting.
add_library(runbot_link STATIC transport.cpp serial_baud_linux.cpp client.cpp device_client.cpp
  telemetry_csv.cpp)
target_include_directories(runbot_link PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(runbot_link PUBLIC runbot_protocol runbot_core)
runbot_strict_warnings(runbot_link)
set_property(GLOBAL APPEND PROPERTY RUNBOT_HOST_TOOL_LIBS runbot_link)
