# Warnings are errors in everything that can run on the robot (core, protocol, bsp,
# drivers, app) and in the host tools alike.
function(runbot_strict_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Werror -Wdouble-promotion -Wconversion -Wsign-conversion
    -Wshadow -Wcast-align -Wnull-dereference -Wno-psabi)
endfunction()

# Freestanding rules for code that goes into the firmware image. On the host the same
# sources are compiled hosted (so tests can link), but with no exceptions/RTTI either way
# they could not rely on them.
function(runbot_firmware_rules target)
  runbot_strict_warnings(${target})
  if(NOT RUNBOT_TARGET STREQUAL "host")
    target_compile_options(${target} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-ffreestanding>)
  endif()
endfunction()
