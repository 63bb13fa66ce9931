// On target (QEMU): drivers::Uart both ways while the 1 kHz control tick runs. QEMU feeds
// the pattern file into USART1 (RXNE interrupt path); every byte is checked in order and
// echoed back through write() (polled transmit path); run_uart_echo.sh then checks the
// echo arrived whole in the output file. The tick handler reads the (synthetic) sensors
// like the firmware's tick does.
#include <cstdint>

#include "bsp/console.hpp"
#include "bsp/control_tick.hpp"
#include "bsp/target_test.hpp"
#include "drivers/sensor_sample.hpp"
#include "drivers/stm32/board_drivers.hpp"
#include "uart_pattern.hpp"

namespace {

struct TickState {
  runbot::drivers::board::BoardDrivers* drivers = nullptr;
  runbot::core::SensorSample sample{};
  volatile std::uint32_t ticks = 0;
  volatile std::uint32_t sensor_failures = 0;
};
TickState g_tick;

void on_tick(void* context) {
  auto* t = static_cast<TickState*>(context);
  if (!runbot::drivers::read_sensor_sample(t->drivers->analog, t->drivers->encoder, t->sample))
    t->sensor_failures = t->sensor_failures + 1u;
  t->ticks = t->ticks + 1u;
}

void say(runbot::drivers::Uart& uart, const char* text) {
  std::uint32_t n = 0;
  while (text[n] != '\0') ++n;
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(text);
  std::uint32_t sent = 0;
  for (std::uint32_t spin = 0; sent < n && spin < 1000000u; ++spin)
    sent += static_cast<std::uint32_t>(uart.write(bytes + sent, n - sent));
}

}  // namespace

extern "C" int target_test_main() {
  const bsp::BootInfo& boot = bsp::target_test_boot();
  auto& d = runbot::drivers::board::init(boot);
  g_tick.drivers = &d;
  if (!bsp::start_control_tick(boot.clocks, 1000u, on_tick, &g_tick)) return 10;
  say(d.uart, "\nUART-ECHO-BEGIN\n");

  std::uint32_t received = 0, mismatches = 0, echoed = 0;
  bool done = false;
  std::uint8_t buf[64];
  // Bounded by the tick (QEMU's clock follows the host's): 20 s for the host side to send
  // everything, then fail instead of hanging; the spin bound is only a backstop.
  const std::uint32_t start_tick = g_tick.ticks;
  for (std::uint32_t spin = 0; !done && g_tick.ticks - start_tick < 20000u && spin < 4000000000u; ++spin) {
    const std::size_t n = d.uart.read(buf, sizeof buf);
    for (std::size_t i = 0; i < n; ++i) {
      const char c = static_cast<char>(buf[i]);
      if (c == uart_pattern::kTerminator) {
        done = true;
        break;
      }
      if (received >= uart_pattern::kTotal || c != uart_pattern::expected(received)) ++mismatches;
      ++received;
      std::uint32_t put = 0;
      for (std::uint32_t s = 0; put == 0 && s < 100000u; ++s)
        put = static_cast<std::uint32_t>(d.uart.write(&buf[i], 1));
      echoed += put;
    }
  }
  say(d.uart, "UART-ECHO-END\n");
  const std::uint32_t ticks = g_tick.ticks;
  bsp::stop_control_tick();
  const runbot::drivers::UartCounters c = d.uart.counters();

  bsp::console_write("uart: received ");
  bsp::console_write_u32(received);
  bsp::console_write(" of ");
  bsp::console_write_u32(uart_pattern::kTotal);
  bsp::console_write(", mismatches ");
  bsp::console_write_u32(mismatches);
  bsp::console_write(", echoed ");
  bsp::console_write_u32(echoed);
  bsp::console_write(", ring drops ");
  bsp::console_write_u32(c.rx_ring_dropped);
  bsp::console_write(", overruns ");
  bsp::console_write_u32(c.rx_overrun);
  bsp::console_write(", ticks during the test ");
  bsp::console_write_u32(ticks);
  bsp::console_write("\n");

  if (!done) return 1;
  if (received != uart_pattern::kTotal || mismatches != 0) return 2;
  if (echoed != received) return 3;
  if (c.rx_ring_dropped != 0 || c.rx_overrun != 0 || c.tx_refused != 0) return 4;
  if (ticks == 0 || g_tick.sensor_failures != 0) return 5;
  return 0;
}
