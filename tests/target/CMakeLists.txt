# On-target tests (stm32f405 preset, label "target"): every sub-folder with a CMakeLists.txt.
include(RunbotSubdirs)
runbot_add_subdirs_with_cmakelists(${CMAKE_CURRENT_SOURCE_DIR})
