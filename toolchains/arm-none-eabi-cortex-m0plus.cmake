# Cortex-M0+ without an FPU: builds only firmware/core and firmware/protocol, so every CI
# run proves the controller core needs neither an FPU nor anything Cortex-M4 specific.
set(RUNBOT_TARGET cortex-m0plus CACHE STRING "RunBot build target" FORCE)
set(RUNBOT_ARCH_FLAGS "-mcpu=cortex-m0plus -mthumb -mfloat-abi=soft")
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake)
