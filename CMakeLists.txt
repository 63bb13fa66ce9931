# RunBot firmware and host tools: one build for three targets, chosen by preset.
#   host           native core + protocol + host tools + every host test (CTest)
#   stm32f405      the firmware image for the robot board (Cortex-M4F) + on-target tests in QEMU
#   cortex-m0plus  core + protocol only, no FPU: proves the core is portable
cmake_minimum_required(VERSION 3.20)

project(runbot
  VERSION 0.1.0
  DESCRIPTION "Reflexive neuronal walking controller for RunBot-class bipeds"
  LANGUAGES C CXX ASM)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# RUNBOT_TARGET is set by the toolchain file of a cross build; a native build is "host".
if(NOT DEFINED RUNBOT_TARGET)
  set(RUNBOT_TARGET host)
endif()
message(STATUS "RunBot target: ${RUNBOT_TARGET}")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(RunbotWarnings)
include(RunbotVersion)

enable_testing()

# Always built: the portable controller core and the protocol shared with the host tool.
add_subdirectory(firmware/core)
add_subdirectory(firmware/protocol)

if(RUNBOT_TARGET STREQUAL "host")
  include(RunbotHostTests)
  add_subdirectory(drivers)
  add_subdirectory(host_tools)
  add_subdirectory(tests)
elseif(RUNBOT_TARGET STREQUAL "stm32f405")
  include(RunbotFirmwareImage)
  include(RunbotTargetTests)
  add_subdirectory(bsp/stm32f405)
  add_subdirectory(drivers)
  add_subdirectory(firmware/app)
  add_subdirectory(tests/target)
elseif(RUNBOT_TARGET STREQUAL "cortex-m0plus")
  include(RunbotFirmwareImage)
  # Size report of the portable libraries on a core without an FPU: the archives (an upper
  # bound) and the core linked into a minimal bare program (what a port really pays).
  runbot_library_size_report(core-size runbot_core runbot_protocol)
  add_subdirectory(tests/portability)
else()
  message(FATAL_ERROR "Unknown RUNBOT_TARGET '${RUNBOT_TARGET}' (host, stm32f405, cortex-m0plus)")
endif()
