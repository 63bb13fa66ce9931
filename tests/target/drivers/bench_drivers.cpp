// Benchmark (not a test): instructions per call of the drivers' control-tick path, under
//   scripts/qemu-run.sh --icount build/<dir>/tests/target/drivers/bench_drivers.elf
// (with -icount shift=0 one TIM2 count is one instruction). The STM32 classes run on the
// real register addresses; QEMU's DMA2/TIM8 are stubs, so this measures the code, not
// the bus. Prints one line per measurement.
#include <cstdint>

#include "bsp/board.hpp"
#include "bsp/console.hpp"
#include "bsp/instruction_counter.hpp"
#include "bsp/regs/adc.hpp"
#include "bsp/regs/dma.hpp"
#include "bsp/regs/gpio.hpp"
#include "bsp/regs/tim.hpp"
#include "bsp/target_test.hpp"
#include "core/parameters.hpp"
#include "drivers/drive_outputs.hpp"
#include "drivers/sensor_sample.hpp"
#include "drivers/stm32/adc_stm32.hpp"
#include "drivers/stm32/encoder_stm32.hpp"
#include "drivers/stm32/hbridge_stm32.hpp"

namespace {
constexpr std::uint32_t kRuns = 1000;
void report(const char* what, std::uint32_t total) {
  bsp::console_write(what);
  bsp::console_write(": ");
  bsp::console_write_u32(total / kRuns);
  bsp::console_write(" instructions per call\n");
}
}  // namespace

extern "C" int target_test_main() {
  using namespace runbot::drivers;
  static stm32::Stm32AnalogInputs adc(bsp::adc::adc1(), bsp::adc::common(), bsp::dma::dma2(), bsp::tim::tim3());
  static stm32::Stm32QuadEncoder enc(bsp::tim::tim4());
  static stm32::Stm32HBridges bridges(bsp::tim::tim8(), bsp::gpio::port(1), bsp::gpio::port(1));
  const bsp::BootInfo& boot = bsp::target_test_boot();
  adc.configure(boot.clocks.pclk2_hz ? boot.clocks.pclk2_hz : 84000000u, 84000000u);
  enc.configure(6);
  bridges.configure(168000000u);
  bridges.enable();
  static runbot::core::ParamSet params;
  const DriverConfig cfg = make_driver_config(params);
  runbot::core::TickOutput out{};
  out.armed = true;
  out.supply_v = 12 << 16;
  runbot::core::SensorSample sample{};
  BridgeCommand cmd[4];

  bsp::instruction_counter_start();
  std::uint32_t t0 = bsp::instruction_counter_read();
  for (std::uint32_t i = 0; i < kRuns; ++i) read_sensor_sample(adc, enc, sample);
  std::uint32_t t1 = bsp::instruction_counter_read();
  report("read_sensor_sample (ADC 8x7 average + encoder)", t1 - t0);

  t0 = bsp::instruction_counter_read();
  for (std::uint32_t i = 0; i < kRuns; ++i) {
    out.joint_voltage_mv[i & 3] = static_cast<std::int32_t>(i) * 7 - 3000;
    bridge_commands(out, cfg, cmd);
    bridges.apply(cmd);
  }
  t1 = bsp::instruction_counter_read();
  report("bridge_commands + HBridges::apply (4 joints)", t1 - t0);
  bridges.all_off();
  return 0;
}
