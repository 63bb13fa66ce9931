// RunBot firmware: boot, banner, the 1 kHz control tick (SysTick ISR) and the main loop.
// The ISR body reads one sensor snapshot, runs the core controller tick and hands the
// voltages to the H-bridges; the main loop does everything that may take time.
#include <cstddef>
#include <cstdint>
#include <new>

#include "banner.hpp"
#include "bsp/boot.hpp"
#include "bsp/console.hpp"
#include "bsp/control_tick.hpp"
#include "bsp/cortex_m4.hpp"
#include "core/controller.hpp"
#include "core/controller_config.hpp"
#include "core/parameters.hpp"
#include "drivers/control_io.hpp"
#include "drivers/drive_outputs.hpp"
#include "drivers/param_set_store.hpp"
#include "drivers/sensor_sample.hpp"
#include "drivers/stm32/board_drivers.hpp"
#include "serial_link.hpp"

namespace {

constexpr std::uint32_t kControlRateHz = 1000u;

struct ControlContext {
  volatile std::uint32_t ticks = 0;
  runbot::drivers::board::BoardDrivers* drivers = nullptr;  // set before the tick starts
  runbot::core::SensorSample sample{};                      // this tick's sensors
  runbot::core::Controller* controller = nullptr;           // set before the tick starts
  runbot::drivers::ControlIo* io = nullptr;
  runbot::drivers::DriverConfig driver_config{};            // main loop writes it, tick masked
};

// Interrupt context: integer only, bounded time.
void control_tick(void* context) {
  auto* ctx = static_cast<ControlContext*>(context);
  if (ctx->io != nullptr && ctx->controller != nullptr) {
    ctx->io->read(ctx->sample);
    const runbot::core::TickOutput& out = ctx->controller->tick(ctx->sample);
    ctx->io->write(out, ctx->driver_config);
    runbot::app::serial_link_on_tick(out, bsp::control_tick_overruns());  // telemetry ring
  } else if (ctx->drivers != nullptr) {
    runbot::drivers::read_sensor_sample(ctx->drivers->analog, ctx->drivers->encoder, ctx->sample);
  }
  ctx->ticks = ctx->ticks + 1u;
}

ControlContext g_control;  // the ISR's state; reached only through the tick's context pointer
runbot::core::ParamSet g_params;  // the one parameter set (main loop only)
// Built in main() (they need the drivers and the compiled config): static storage, no heap.
alignas(runbot::core::Controller) unsigned char g_controller_mem[sizeof(runbot::core::Controller)];
alignas(runbot::drivers::ControlIo) unsigned char g_io_mem[sizeof(runbot::drivers::ControlIo)];
runbot::core::ControllerConfig g_next_config;  // compiled outside the critical section

// Main loop, after a parameter change (serial protocol set/load/defaults): compile with
// floats outside the critical section, hand over with the tick masked (Controller::configure
// must not run while tick() runs).
void apply_params(const runbot::core::ParamSet& params, void*) {
  g_next_config = runbot::core::compile_config(params);
  const runbot::drivers::DriverConfig driver_config = runbot::drivers::make_driver_config(params);
  bsp::cm4::disable_irq();
  g_control.controller->configure(g_next_config);
  g_control.driver_config = driver_config;
  bsp::cm4::enable_irq();
}

}  // namespace

int main() {
  const bsp::BootInfo boot = bsp::init();
  bsp::console_init(boot.clocks);
  runbot::app::print_banner(boot);
  bsp::console_write(runbot::drivers::board::banner_line(boot.emulator));
  bsp::console_write("\n");
  g_control.drivers = &runbot::drivers::board::init(boot);  // bridges off, ADC running
  runbot::drivers::board::BoardDrivers& drv = *g_control.drivers;
  // From here USART1 belongs to drivers::Uart (the polled console must not be used).

  // Parameters: the store's newest valid record, else the defaults (LoadReport says which).
  const runbot::drivers::LoadReport loaded = runbot::drivers::load_param_set(drv.params, g_params);
  auto* controller = new (g_controller_mem) runbot::core::Controller(runbot::core::compile_config(g_params));
  auto* io = new (g_io_mem) runbot::drivers::ControlIo(drv.analog, drv.encoder, drv.bridges);
  g_control.driver_config = runbot::drivers::make_driver_config(g_params);
  g_control.controller = controller;
  g_control.io = io;

  // The serial protocol (docs/protocol.md): requests, telemetry, the text console.
  runbot::app::SerialLinkParts link;
  link.uart = &drv.uart;
  link.params = &g_params;
  link.controller = controller;
  link.apply_params = &apply_params;
  link.store = &drv.params;
  link.reboot = &bsp::system_reset;
  link.board = boot.emulator ? "stm32f405 (QEMU netduinoplus2)" : "stm32f405";
  link.tick_hz = static_cast<std::uint16_t>(kControlRateHz);
  link.params_are_defaults = loaded.defaults_in_use;  // `runbot info` shows it
  link.store_in_ram = loaded.ram_backed;
  runbot::app::serial_link_init(link);

  const char* tick_line = "control tick: 1000 Hz (SysTick)\r\n";
  if (!bsp::start_control_tick(boot.clocks, kControlRateHz, control_tick, &g_control)) {
    tick_line = "control tick: cannot make 1000 Hz from this clock\r\n";
  }
  std::size_t n = 0;
  while (tick_line[n] != '\0') ++n;
  drv.uart.write(reinterpret_cast<const std::uint8_t*>(tick_line), n);  // text: hosts skip it

  for (;;) {
    runbot::app::serial_link_poll();  // bounded work per pass, never waits
  }
}
