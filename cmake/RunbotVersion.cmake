# Firmware version and git revision for the boot banner and the protocol's hello reply.
find_package(Git QUIET)
set(RUNBOT_GIT_REVISION "unknown")
if(GIT_FOUND AND EXISTS "${CMAKE_SOURCE_DIR}/.git")
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    OUTPUT_VARIABLE RUNBOT_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
    ERROR_QUIET RESULT_VARIABLE _git_rc)
  if(NOT _git_rc EQUAL 0 OR RUNBOT_GIT_REVISION STREQUAL "")
    set(RUNBOT_GIT_REVISION "unknown")
  endif()
endif()
set(RUNBOT_VERSION_HEADER_DIR ${CMAKE_BINARY_DIR}/generated)
configure_file(${CMAKE_SOURCE_DIR}/cmake/build_info.hpp.in
  ${RUNBOT_VERSION_HEADER_DIR}/runbot/build_info.hpp @ONLY)
