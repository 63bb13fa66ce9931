// libFuzzer entry (clang -fsanitize=fuzzer,address,undefined).
#include <cstddef>
#include <cstdint>

#include "fuzz_protocol_body.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  runbot::fuzz::fuzz_one(data, size);
  return 0;
}
