# Shared part of the arm-none-eabi GCC toolchain files. Included by the per-core files,
# which set RUNBOT_ARCH_FLAGS and RUNBOT_TARGET first.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

find_program(RUNBOT_ARM_GCC arm-none-eabi-gcc)
if(NOT RUNBOT_ARM_GCC)
  # One plain line that says what to install (NOTICE prints no CMake context), then stop
  # before compiler detection would bury it in a backtrace.
  message(NOTICE "error: arm-none-eabi-gcc not found; install it: apt-get install gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib (or run scripts/ensure-deps.sh)")
  message(FATAL_ERROR "missing cross toolchain (see the line above)")
endif()
get_filename_component(RUNBOT_ARM_BIN "${RUNBOT_ARM_GCC}" DIRECTORY)

set(CMAKE_C_COMPILER   ${RUNBOT_ARM_BIN}/arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER ${RUNBOT_ARM_BIN}/arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER ${RUNBOT_ARM_BIN}/arm-none-eabi-gcc)
set(CMAKE_OBJCOPY      ${RUNBOT_ARM_BIN}/arm-none-eabi-objcopy CACHE FILEPATH "")
set(CMAKE_SIZE         ${RUNBOT_ARM_BIN}/arm-none-eabi-size CACHE FILEPATH "")
set(CMAKE_NM           ${RUNBOT_ARM_BIN}/arm-none-eabi-nm CACHE FILEPATH "")

# Compiler checks link a program: there is no OS, so test with a static library.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# Firmware rules: no exceptions, no RTTI, no heap-backed runtime, sections for --gc-sections.
set(RUNBOT_FW_FLAGS "${RUNBOT_ARCH_FLAGS} -ffunction-sections -fdata-sections -fno-common")
set(CMAKE_C_FLAGS_INIT   "${RUNBOT_FW_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT "${RUNBOT_FW_FLAGS} -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit")
set(CMAKE_ASM_FLAGS_INIT "${RUNBOT_ARCH_FLAGS}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${RUNBOT_ARCH_FLAGS} -nostartfiles -Wl,--gc-sections")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
