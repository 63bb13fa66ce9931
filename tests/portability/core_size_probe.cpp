// The smallest real user of the core on a bare Cortex-M0+ (no FPU, no board): compile a
// config, change a parameter, tick once. Linked with --gc-sections, its size is what the
// core costs a port (flash) and what it needs in static RAM; the cortex-m0plus preset
// prints it. Not run: there is no M0+ machine in QEMU's default set that we target.
#include <cstddef>

#include "core/controller.hpp"
#include "core/faults.hpp"
#include "core/parameters.hpp"

namespace {
runbot::core::ParamSet g_params;
runbot::core::Controller g_controller{runbot::core::compile_config(g_params)};
}  // namespace

extern "C" int size_probe_main() {
  runbot::core::SensorSample s{};
  (void)g_params.set("hip.gain", 2.0f, false);
  g_controller.configure(runbot::core::compile_config(g_params));
  return g_controller.tick(s).joint_voltage_mv[0] +
         static_cast<int>(runbot::core::param_dictionary_hash() & 1u) +
         static_cast<int>(runbot::core::priority_rule_violations(g_params)) +
         (runbot::core::fault_bit_name(1u) != nullptr);
}

extern "C" {
// What GCC may call even in freestanding code.
void* memset(void* d, int c, std::size_t n) {
  auto* p = static_cast<unsigned char*>(d);
  while (n--) *p++ = static_cast<unsigned char>(c);
  return d;
}
void* memcpy(void* d, const void* src, std::size_t n) {
  auto* p = static_cast<unsigned char*>(d);
  const auto* q = static_cast<const unsigned char*>(src);
  while (n--) *p++ = *q++;
  return d;
}
int atexit(void (*)()) { return 0; }
void* __dso_handle = nullptr;
[[noreturn]] void _start() {
  (void)size_probe_main();
  for (;;) {
  }
}
}
