// On target: a requested reset survives in no-init RAM. First boot: request a reset.
// Second boot: the reset cause is "software" and the boot counter went up by one.
#include <cstdint>

#include "bsp/boot.hpp"
#include "bsp/console.hpp"
#include "bsp/target_test.hpp"

extern "C" int target_test_main() {
  const bsp::BootInfo& boot = bsp::target_test_boot();
  bsp::console_write("boot ");
  bsp::console_write_u32(boot.boot_count);
  bsp::console_write(", reset cause: ");
  bsp::console_write(bsp::reset_cause_name(boot.reset_cause));
  bsp::console_write("\n");
  if (boot.boot_count == 1u) {
    bsp::system_reset();  // comes back as boot 2
  }
  if (boot.boot_count != 2u) return 1;
  return boot.reset_cause == bsp::ResetCause::software ? 0 : 2;
}
