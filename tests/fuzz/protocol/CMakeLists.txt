# Fuzzing the frame decoder + dispatcher (label fuzz, a few seconds each in CI).
#   clang with libFuzzer: fuzz_protocol (-fsanitize=fuzzer,address,undefined), run bounded;
#   otherwise (gcc):      fuzz_protocol_random, a fixed-seed random-input driver under
#                         AddressSanitizer + UndefinedBehaviorSanitizer.
# The protocol and core sources are compiled into the target with the sanitizers (the
# normal libraries are built without them).
include(CheckCXXSourceCompiles)
file(GLOB _fuzz_sources CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/firmware/protocol/*.cpp ${CMAKE_SOURCE_DIR}/firmware/core/*.cpp)
set(_san -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)

set(_have_libfuzzer OFF)
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer")
  check_cxx_source_compiles(
    "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }"
    RUNBOT_HAVE_LIBFUZZER)
  unset(CMAKE_REQUIRED_FLAGS)
  if(RUNBOT_HAVE_LIBFUZZER)
    set(_have_libfuzzer ON)
  endif()
endif()

if(_have_libfuzzer)
  add_executable(fuzz_protocol fuzz_libfuzzer.cpp ${_fuzz_sources})
  target_compile_options(fuzz_protocol PRIVATE -fsanitize=fuzzer ${_san})
  target_link_options(fuzz_protocol PRIVATE -fsanitize=fuzzer ${_san})
  set(_fuzz_cmd fuzz_protocol -max_total_time=5 -seed=1 -max_len=600)
  set(_fuzz_target fuzz_protocol)
else()
  add_executable(fuzz_protocol_random fuzz_random_driver.cpp ${_fuzz_sources})
  target_compile_options(fuzz_protocol_random PRIVATE ${_san})
  target_link_options(fuzz_protocol_random PRIVATE ${_san})
  set(_fuzz_cmd fuzz_protocol_random 200000 5)
  set(_fuzz_target fuzz_protocol_random)
endif()
target_include_directories(${_fuzz_target} PRIVATE ${CMAKE_SOURCE_DIR}/firmware ${RUNBOT_VERSION_HEADER_DIR})
runbot_strict_warnings(${_fuzz_target})
add_test(NAME fuzz_protocol COMMAND ${_fuzz_cmd})
set_tests_properties(fuzz_protocol PROPERTIES LABELS fuzz TIMEOUT 60)
