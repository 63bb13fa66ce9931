# On-target golden-vector replay of the controller core (bit-identical to the host).
runbot_add_target_test(NAME target_core_golden SOURCES test_core_golden.cpp LIBS runbot_core TIMEOUT 60)
target_include_directories(target_core_golden PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
