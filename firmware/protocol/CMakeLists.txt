# firmware/protocol: frame codec, CRC, messages, dispatcher. Freestanding; compiled into
# the firmware and into the host tool, so both sides share one implementation.
file(GLOB RUNBOT_PROTOCOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(runbot_protocol STATIC ${RUNBOT_PROTOCOL_SOURCES})
target_include_directories(runbot_protocol PUBLIC ${CMAKE_SOURCE_DIR}/firmware ${RUNBOT_VERSION_HEADER_DIR})
target_link_libraries(runbot_protocol PUBLIC runbot_core)
runbot_firmware_rules(runbot_protocol)
add_dependencies(runbot_protocol runbot_build_info)  # the hello reply carries the git revision
