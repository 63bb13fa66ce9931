# Firmware version and git revision for the boot banner and the protocol's hello reply.
# The header is (re)written at build time by cmake/write_build_info.cmake, so a commit
# after configuring still shows in the next build; configure_file leaves the file alone
# when nothing changed, so an unchanged revision rebuilds nothing.
set(RUNBOT_VERSION_HEADER_DIR ${CMAKE_BINARY_DIR}/generated)
set(_runbot_build_info_args
  -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
  -DOUTPUT=${RUNBOT_VERSION_HEADER_DIR}/runbot/build_info.hpp
  -DPROJECT_VERSION=${PROJECT_VERSION}
  -DPROJECT_VERSION_MAJOR=${PROJECT_VERSION_MAJOR}
  -DPROJECT_VERSION_MINOR=${PROJECT_VERSION_MINOR}
  -DPROJECT_VERSION_PATCH=${PROJECT_VERSION_PATCH}
  -DRUNBOT_TARGET=${RUNBOT_TARGET})
# Once now, so the header exists for the first build's dependency scan.
execute_process(COMMAND ${CMAKE_COMMAND} ${_runbot_build_info_args}
  -P ${CMAKE_SOURCE_DIR}/cmake/write_build_info.cmake)
add_custom_target(runbot_build_info
  COMMAND ${CMAKE_COMMAND} ${_runbot_build_info_args} -P ${CMAKE_SOURCE_DIR}/cmake/write_build_info.cmake
  BYPRODUCTS ${RUNBOT_VERSION_HEADER_DIR}/runbot/build_info.hpp
  COMMENT "build info (git revision)"
  VERBATIM)
