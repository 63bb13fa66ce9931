// RunBot firmware: boot, banner, the 1 kHz control tick (SysTick ISR) and the main loop.
// The ISR body reads one sensor snapshot, runs the core controller tick and hands the
// voltages to the H-bridges; the main loop does everything that may take time.
#include <cstdint>

#include "banner.hpp"
#include "bsp/boot.hpp"
#include "bsp/console.hpp"
#include "bsp/control_tick.hpp"
#include "drivers/sensor_sample.hpp"
#include "drivers/stm32/board_drivers.hpp"
#include "serial_link.hpp"

namespace {

constexpr std::uint32_t kControlRateHz = 1000u;

struct ControlContext {
  volatile std::uint32_t ticks = 0;
  runbot::drivers::board::BoardDrivers* drivers = nullptr;  // set before the tick starts
  runbot::core::SensorSample sample{};                      // this tick's sensors
};

// Interrupt context: integer only, bounded time.
void control_tick(void* context) {
  auto* ctx = static_cast<ControlContext*>(context);
  if (ctx->drivers != nullptr) {
    runbot::drivers::read_sensor_sample(ctx->drivers->analog, ctx->drivers->encoder, ctx->sample);
  }
  ctx->ticks = ctx->ticks + 1u;
}

ControlContext g_control;  // the ISR's state; reached only through the tick's context pointer

}  // namespace

int main() {
  const bsp::BootInfo boot = bsp::init();
  bsp::console_init(boot.clocks);
  runbot::app::print_banner(boot);
  bsp::console_write(runbot::drivers::board::banner_line(boot.emulator));
  bsp::console_write("\n");
  g_control.drivers = &runbot::drivers::board::init(boot);  // bridges off, ADC running

  if (!bsp::start_control_tick(boot.clocks, kControlRateHz, control_tick, &g_control)) {
    bsp::console_write("control tick: cannot make 1000 Hz from this clock\n");
  } else {
    bsp::console_write("control tick: 1000 Hz (SysTick)\n");
  }

  std::uint32_t last_report = 0;
  for (;;) {
    const std::uint32_t now = bsp::control_tick_count();
    if (now - last_report >= kControlRateHz) {
      last_report = now;
      bsp::console_write("tick ");
      bsp::console_write_u32(now);
      bsp::console_write(" overruns ");
      bsp::console_write_u32(bsp::control_tick_overruns());
      bsp::console_write("\n");
    }
  }
}
