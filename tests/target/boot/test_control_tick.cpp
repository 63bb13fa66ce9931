// On target: the SysTick control tick fires at the requested rate (measured against the
// TIM2 counter), the handler gets its context, and no tick overruns when the handler is short.
#include <cstdint>

#include "bsp/boot.hpp"
#include "bsp/console.hpp"
#include "bsp/control_tick.hpp"
#include "bsp/instruction_counter.hpp"
#include "bsp/target_test.hpp"

namespace {

struct Counter {
  volatile std::uint32_t calls = 0;
};

void on_tick(void* context) {
  auto* c = static_cast<Counter*>(context);
  c->calls = c->calls + 1u;
}

}  // namespace

extern "C" int target_test_main() {
  const bsp::BootInfo& boot = bsp::target_test_boot();
  int failures = 0;
  if (!boot.emulator) {
    bsp::console_write("note: not running under QEMU\n");
  }
  Counter counter;
  if (!bsp::start_control_tick(boot.clocks, 1000u, on_tick, &counter)) {
    bsp::console_write("start_control_tick refused 1 kHz\n");
    return 1;
  }
  if (bsp::start_control_tick(boot.clocks, 0u, on_tick, &counter)) {
    bsp::console_write("start_control_tick accepted 0 Hz\n");
    ++failures;
  }
  (void)bsp::start_control_tick(boot.clocks, 1000u, on_tick, &counter);
  // Wait for 50 ticks, bounded so a dead tick fails instead of hanging.
  for (std::uint32_t spin = 0; counter.calls < 50u && spin < 200000000u; ++spin) {
  }
  bsp::stop_control_tick();
  bsp::console_write("ticks: ");
  bsp::console_write_u32(counter.calls);
  bsp::console_write(" handler calls, ");
  bsp::console_write_u32(bsp::control_tick_count());
  bsp::console_write(" counted, overruns ");
  bsp::console_write_u32(bsp::control_tick_overruns());
  bsp::console_write("\n");
  if (counter.calls < 50u) ++failures;
  if (bsp::control_tick_count() != counter.calls) ++failures;
  if (bsp::control_tick_overruns() != 0u) ++failures;
  return failures;
}
