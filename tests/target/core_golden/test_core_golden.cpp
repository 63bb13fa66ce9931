// On target (Cortex-M4 build in QEMU): the host-generated golden vectors replay bit for
// bit (every field of every TickOutput), so the firmware computes what the host tests,
// the simulator and `runbot replay` compute.
#include "bsp/console.hpp"
#include "bsp/target_test.hpp"
#include "golden_replay.hpp"

extern "C" int target_test_main() {
  const runbot::golden::ReplayReport r = runbot::golden::replay_all();
  bsp::console_write("core_golden: scenarios ");
  bsp::console_write_u32(static_cast<std::uint32_t>(r.scenarios));
  bsp::console_write(", vectors ");
  bsp::console_write_u32(static_cast<std::uint32_t>(r.vectors));
  bsp::console_write(", mismatches ");
  bsp::console_write_u32(static_cast<std::uint32_t>(r.mismatches));
  bsp::console_write("\n");
  if (r.mismatches != 0) {
    bsp::console_write("first mismatch: scenario ");
    bsp::console_write_i32(r.first_bad_scenario);
    bsp::console_write(" tick ");
    bsp::console_write_i32(r.first_bad_tick);
    bsp::console_write("\n");
  }
  return (r.mismatches == 0 && r.vectors > 0) ? 0 : 1;
}
