# Host tests. Each area keeps its tests in its own folder with its own CMakeLists.txt:
#   tests/unit/<area>/   fast unit tests               label: unit
#   tests/sim/<area>/    simulator and scenario tests  label: sim
#   tests/fuzz/<area>/   bounded fuzz runs             label: fuzz
#   tests/e2e/<area>/    host tool against firmware in QEMU  label: e2e
# On-target tests (label: target) live in tests/target and are built by the stm32f405 preset.
add_library(runbot_check STATIC support/check_main.cpp)
target_include_directories(runbot_check PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)

include(RunbotSubdirs)
foreach(area unit sim fuzz e2e)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${area})
    runbot_add_subdirs_with_cmakelists(${CMAKE_CURRENT_SOURCE_DIR}/${area})
  endif()
endforeach()
