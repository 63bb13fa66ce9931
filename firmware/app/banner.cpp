#include "banner.hpp"

#include "bsp/console.hpp"
#include "runbot/build_info.hpp"

namespace runbot::app {

void print_banner(const bsp::BootInfo& boot) {
  using bsp::console_write;
  console_write("\n");
  console_write(build_info::kName);
  console_write(" ");
  console_write(build_info::kVersion);
  console_write(" (git ");
  console_write(build_info::kGitRevision);
  console_write(")\n");
  console_write("board: STM32F405");
  console_write(boot.emulator ? " (QEMU netduinoplus2: RCC, ADC, GPIO, IWDG, flash are stubs)\n"
                              : "\n");
  console_write("clock: ");
  console_write(bsp::clock_source_name(boot.clocks.source));
  console_write("\n");
  console_write("reset cause: ");
  console_write(bsp::reset_cause_name(boot.reset_cause));
  console_write(", boot #");
  bsp::console_write_u32(boot.boot_count);
  console_write("\n");
  if (boot.reset_cause == bsp::ResetCause::fault) {
    console_write("last fault: ");
    console_write(bsp::fault_kind_name(boot.last_fault.kind));
    console_write(" pc=");
    bsp::console_write_hex32(boot.last_fault.pc);
    console_write(" lr=");
    bsp::console_write_hex32(boot.last_fault.lr);
    console_write(" cfsr=");
    bsp::console_write_hex32(boot.last_fault.cfsr);
    console_write(" hfsr=");
    bsp::console_write_hex32(boot.last_fault.hfsr);
    console_write("\n");
  }
}

}  // namespace runbot::app
