// On target (QEMU): the drivers' half of the firmware's control tick with the real core,
// in the SysTick ISR at 1 kHz: synthetic sensors in, controller tick, bridges out. Armed,
// the bridges come on and get commands; a disconnected potentiometer (0 counts, what the
// board's pull-down gives) makes the core report a sensor fault and the bridges go off.
#include <cstdint>

#include "bsp/console.hpp"
#include "bsp/control_tick.hpp"
#include "bsp/target_test.hpp"
#include "core/controller.hpp"
#include "core/controller_config.hpp"
#include "core/parameters.hpp"
#include "drivers/control_io.hpp"
#include "drivers/stm32/board_drivers.hpp"

namespace {

struct Tick {
  runbot::drivers::ControlIo* io = nullptr;
  runbot::core::Controller* controller = nullptr;
  runbot::drivers::DriverConfig cfg{};
  runbot::core::SensorSample sample{};
  volatile bool unplug_knee_left = false;
  volatile std::uint32_t ticks = 0;
  volatile std::uint32_t ticks_enabled = 0;
  volatile std::uint32_t ticks_with_voltage = 0;
  volatile std::uint32_t ticks_pot_fault = 0;
};
Tick g;

void on_tick(void* context) {
  auto* t = static_cast<Tick*>(context);
  t->io->read(t->sample);
  if (t->unplug_knee_left) t->sample.joint_adc[1] = 0;
  const runbot::core::TickOutput& out = t->controller->tick(t->sample);
  t->io->write(out, t->cfg);
  t->ticks = t->ticks + 1u;
  if ((out.fault_bits & runbot::core::kFaultPotRailKneeLeft) != 0) t->ticks_pot_fault = t->ticks_pot_fault + 1u;
  bool any_voltage = false;
  for (int j = 0; j < 4; ++j) any_voltage = any_voltage || out.joint_voltage_mv[j] != 0;
  if (any_voltage) t->ticks_with_voltage = t->ticks_with_voltage + 1u;
}

void wait_ticks(std::uint32_t n) {
  const std::uint32_t start = g.ticks;
  for (std::uint32_t spin = 0; g.ticks - start < n && spin < 2000000000u; ++spin) {
  }
}

}  // namespace

extern "C" int target_test_main() {
  const bsp::BootInfo& boot = bsp::target_test_boot();
  auto& d = runbot::drivers::board::init(boot);
  static runbot::core::ParamSet params;
  static runbot::core::Controller controller(runbot::core::compile_config(params));
  static runbot::drivers::ControlIo io(d.analog, d.encoder, d.bridges);
  g.io = &io;
  g.controller = &controller;
  g.cfg = runbot::drivers::make_driver_config(params);
  controller.set_armed(true);
  if (!bsp::start_control_tick(boot.clocks, 1000u, on_tick, &g)) return 1;

  wait_ticks(600);  // a third of a synthetic gait cycle
  const bool on_while_armed = d.bridges.enabled();
  const std::uint32_t voltage_ticks = g.ticks_with_voltage;
  g.unplug_knee_left = true;
  wait_ticks(20);
  const bool off_on_fault = !d.bridges.enabled();
  const std::uint32_t fault_ticks = g.ticks_pot_fault;
  bsp::stop_control_tick();

  bsp::console_write("control tick: ");
  bsp::console_write_u32(g.ticks);
  bsp::console_write(" ticks, ");
  bsp::console_write_u32(voltage_ticks);
  bsp::console_write(" with a joint voltage, pot faults ");
  bsp::console_write_u32(fault_ticks);
  bsp::console_write(", bridge switch-offs ");
  bsp::console_write_u32(io.switch_offs());
  bsp::console_write(", tick overruns ");
  bsp::console_write_u32(bsp::control_tick_overruns());
  bsp::console_write("\n");
  if (g.ticks < 600u) return 2;
  if (!on_while_armed || voltage_ticks == 0) return 3;
  if (!off_on_fault || fault_ticks == 0 || io.switch_offs() != 1u) return 4;
  if (io.failed_snapshots() != 0 || io.stale_snapshots() != 0) return 5;
  return 0;
}
