# STM32F405 (Cortex-M4F, single-precision FPU, hard-float ABI).
set(RUNBOT_TARGET stm32f405 CACHE STRING "RunBot build target" FORCE)
set(RUNBOT_ARCH_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake)
