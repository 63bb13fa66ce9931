# cortex-m0plus preset: link the core into a minimal bare program and print its size.
add_executable(core_size_probe core_size_probe.cpp)
target_link_libraries(core_size_probe PRIVATE runbot_core)
runbot_firmware_rules(core_size_probe)
set_source_files_properties(core_size_probe.cpp PROPERTIES COMPILE_OPTIONS "-fno-builtin")
target_link_options(core_size_probe PRIVATE -nostdlib -Wl,--gc-sections -Wl,-e,_start)
target_link_libraries(core_size_probe PRIVATE gcc)
set_target_properties(core_size_probe PROPERTIES SUFFIX ".elf")
add_custom_command(TARGET core_size_probe POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E echo "size report (cortex-m0plus): the core linked into a minimal program (flash = text + data, static RAM = data + bss)"
  COMMAND ${CMAKE_SIZE} -B $<TARGET_FILE:core_size_probe>
  VERBATIM)
