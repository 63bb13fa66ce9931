# Firmware image outputs: .elf (the target), .bin, .hex, .map, and a size report
# (text/data/bss) printed at the end of every build that relinks it.
function(runbot_firmware_image target)
  runbot_link_for_board(${target})
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND ${CMAKE_OBJCOPY} -O binary $<TARGET_FILE:${target}> $<TARGET_FILE_DIR:${target}>/$<TARGET_FILE_BASE_NAME:${target}>.bin
    COMMAND ${CMAKE_OBJCOPY} -O ihex $<TARGET_FILE:${target}> $<TARGET_FILE_DIR:${target}>/$<TARGET_FILE_BASE_NAME:${target}>.hex
    COMMAND ${CMAKE_COMMAND} -E echo "size report: $<TARGET_FILE_NAME:${target}> (flash = text + data, RAM = data + bss)"
    COMMAND ${CMAKE_SIZE} -B $<TARGET_FILE:${target}>
    VERBATIM)
endfunction()

# Size of portable libraries on a bare core (no image is linked for cortex-m0plus):
# the sum over every object of the archives, printed by `size -t`.
function(runbot_library_size_report name)
  set(files)
  foreach(lib ${ARGN})
    list(APPEND files $<TARGET_FILE:${lib}>)
  endforeach()
  add_custom_target(${name} ALL
    COMMAND ${CMAKE_COMMAND} -E echo "size report (${RUNBOT_TARGET}): ${ARGN}"
    COMMAND ${CMAKE_SIZE} -t -B ${files}
    DEPENDS ${ARGN}
    VERBATIM)
endfunction()
