runbot_add_host_test(NAME unit_crc SOURCES test_crc.cpp LIBS runbot_core LABELS unit)
