// On target (QEMU): the board drivers come up in the emulator without hanging, say so,
// and behave: the synthetic ADC moves once per tick, the parameter store works in RAM
// (and says so), the H-bridges stay off until enabled, the watchdog starts and is kicked.
#include <cstdint>

#include "bsp/console.hpp"
#include "bsp/control_tick.hpp"
#include "bsp/target_test.hpp"
#include "drivers/sensor_sample.hpp"
#include "bsp/board.hpp"
#include "bsp/regs/flash.hpp"
#include "drivers/stm32/board_drivers.hpp"
#include "drivers/stm32/flash_stm32.hpp"

namespace {

struct Sink : runbot::drivers::ParamSink {
  std::uint32_t sum = 0, count = 0;
  bool apply(std::uint16_t id, std::uint32_t bits) override {
    sum += id * 7u + bits;
    ++count;
    return true;
  }
};

struct TickState {
  runbot::drivers::board::BoardDrivers* d = nullptr;
  runbot::core::SensorSample sample{};
  std::uint32_t first_sequence = 0, last_sequence = 0;
  volatile std::uint32_t ticks = 0;
};
TickState g;

void on_tick(void* context) {
  auto* t = static_cast<TickState*>(context);
  std::uint32_t seq = 0;
  runbot::drivers::read_sensor_sample(t->d->analog, t->d->encoder, t->sample, &seq);
  if (t->ticks == 0) t->first_sequence = seq;
  t->last_sequence = seq;
  t->ticks = t->ticks + 1u;
}

int fail(const char* why, int code) {
  bsp::console_write(why);
  bsp::console_write("\n");
  return code;
}

}  // namespace

extern "C" int target_test_main() {
  const bsp::BootInfo& boot = bsp::target_test_boot();
  auto& d = runbot::drivers::board::init(boot);
  bsp::console_write(runbot::drivers::board::banner_line(boot.emulator));
  bsp::console_write("\n");
  if (!boot.emulator) bsp::console_write("note: not under QEMU, the checks below expect it\n");

  // Tick: the synthetic gait advances one step per tick.
  g.d = &d;
  if (!bsp::start_control_tick(boot.clocks, 1000u, on_tick, &g)) return fail("no tick", 1);
  for (std::uint32_t spin = 0; g.ticks < 200u && spin < 100000000u; ++spin) {
  }
  bsp::stop_control_tick();
  if (g.ticks < 200u) return fail("tick did not run", 2);
  if (g.last_sequence - g.first_sequence + 1u != g.ticks) return fail("one snapshot per tick", 3);
  if (g.sample.supply_adc != 1489u) return fail("synthetic supply", 4);
  if (g.sample.boom_encoder_count <= 0) return fail("synthetic boom did not move", 5);

  // H-bridges: off at init, on only when enabled, off again.
  if (d.bridges.enabled()) return fail("bridges enabled at init", 6);
  d.bridges.enable();
  const runbot::drivers::BridgeCommand cmd[4] = {};
  d.bridges.apply(cmd);
  d.bridges.all_off();
  if (d.bridges.enabled()) return fail("bridges still enabled", 7);

  // Parameter store: RAM-backed under the emulator, a real round trip, refused when armed.
  Sink empty;
  const runbot::drivers::LoadReport r0 = d.params.load(empty);
  if (!r0.defaults_in_use || (boot.emulator && !r0.ram_backed)) return fail("store flags", 8);
  const runbot::drivers::ParamPair pairs[3] = {{1, 100}, {2, 200}, {9, 0x3F800000u}};
  if (d.params.save(pairs, 3, true) != runbot::drivers::SaveStatus::refused_motors_armed)
    return fail("save while armed not refused", 9);
  if (d.params.save(pairs, 3, false) != runbot::drivers::SaveStatus::ok) return fail("save", 10);
  Sink got;
  const runbot::drivers::LoadReport r1 = d.params.load(got);
  if (r1.defaults_in_use || got.count != 3 || got.sum != (7u + 100u) + (14u + 200u) + (63u + 0x3F800000u))
    return fail("load after save", 11);

  // The real flash driver under QEMU's stub controller: no hang, and the read-back tells
  // the truth (this is why the store runs on RAM there).
  if (boot.emulator) {
    static volatile std::uint32_t* const mem[2] = {
        reinterpret_cast<volatile std::uint32_t*>(bsp::flash::sector_address(bsp::board::kParamSectorFirst)),
        reinterpret_cast<volatile std::uint32_t*>(bsp::flash::sector_address(bsp::board::kParamSectorFirst + 1u))};
    runbot::drivers::stm32::Stm32Flash real(bsp::flash::regs(), bsp::board::kParamSectorFirst, mem, 4096u);
    if (real.erase(0) == runbot::drivers::FlashStatus::ok) return fail("stub flash erase claimed ok", 13);
    if (real.program(0, 0, 0x12345678u) == runbot::drivers::FlashStatus::ok)
      return fail("stub flash program claimed ok", 14);
  }

  // Watchdog: under QEMU the IWDG is a stub, start and kick must simply return.
  if (!d.watchdog.start(100)) return fail("watchdog start", 12);
  d.watchdog.kick();
  bsp::console_write("board drivers: ticks ");
  bsp::console_write_u32(g.ticks);
  bsp::console_write(", boom count ");
  bsp::console_write_i32(g.sample.boom_encoder_count);
  bsp::console_write(", hip_left ");
  bsp::console_write_u32(g.sample.joint_adc[0]);
  bsp::console_write("\n");
  return 0;
}
