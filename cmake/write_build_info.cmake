# cmake -P script: writes build_info.hpp from cmake/build_info.hpp.in with the current git
# revision (or "unknown" outside a checkout). Inputs: SOURCE_DIR, OUTPUT, PROJECT_VERSION*,
# RUNBOT_TARGET.
set(RUNBOT_GIT_REVISION "unknown")
find_program(_git git)
if(_git AND EXISTS "${SOURCE_DIR}/.git")
  execute_process(COMMAND ${_git} rev-parse --short=12 HEAD
    WORKING_DIRECTORY ${SOURCE_DIR}
    OUTPUT_VARIABLE _rev OUTPUT_STRIP_TRAILING_WHITESPACE
    ERROR_QUIET RESULT_VARIABLE _rc)
  if(_rc EQUAL 0 AND NOT _rev STREQUAL "")
    set(RUNBOT_GIT_REVISION "${_rev}")
  endif()
endif()
configure_file(${SOURCE_DIR}/cmake/build_info.hpp.in ${OUTPUT} @ONLY)
