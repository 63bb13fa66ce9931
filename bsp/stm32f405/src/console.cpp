// Polled USART1 console (RM0090 30.6). Each byte waits for TXE a bounded number of polls,
// so a dead or unclocked UART loses text instead of hanging the boot.
#include "bsp/console.hpp"

#include "bsp/board.hpp"
#include "bsp/rcc.hpp"
#include "bsp/regs/gpio.hpp"
#include "bsp/regs/usart.hpp"

namespace bsp {

namespace {

constexpr unsigned kTxPin = board::kUartTxPin.pin;  // PA9  USART1_TX
constexpr unsigned kRxPin = board::kUartRxPin.pin;  // PA10 USART1_RX
constexpr unsigned kAfUsart1 = board::kUartAf;
static_assert(board::kUartTxPin.port == board::kPortA && board::kUartRxPin.port == board::kPortA,
              "the console enables GPIOA only");
constexpr std::uint32_t kTxePolls = 100000u;

void put(char c) {
  auto& u = usart::usart1();
  for (std::uint32_t i = 0; i < kTxePolls && (u.SR & usart::kSrTxe) == 0u; ++i) {
  }
  u.DR = static_cast<std::uint8_t>(c);
}

}  // namespace

void console_init(const ClockTree& clocks, std::uint32_t baud) {
  auto& rcc = rcc::regs();
  rcc.AHB1ENR = rcc.AHB1ENR | rcc::kAhb1EnGpioA;
  rcc.APB2ENR = rcc.APB2ENR | rcc::kApb2EnUsart1;

  // PA9 (TX), PA10 (RX): alternate function 7, high speed, RX pulled up (idle high).
  auto& gpio = gpio::port(0);
  gpio::set_alternate(gpio, kTxPin, kAfUsart1);
  gpio::set_alternate(gpio, kRxPin, kAfUsart1);
  gpio::set_speed_high(gpio, kTxPin);
  gpio::set_speed_high(gpio, kRxPin);
  gpio::set_pull(gpio, kRxPin, gpio::Pull::up);

  // Oversampling by 16: BRR = fPCLK / baud, rounded (mantissa.fraction in 12.4).
  auto& u = usart::usart1();
  u.CR1 = 0u;
  u.BRR = (clocks.pclk2_hz + baud / 2u) / baud;
  u.CR1 = usart::kCr1Ue | usart::kCr1Te | usart::kCr1Re;
}

void console_write(const char* text) {
  for (; *text != '\0'; ++text) {
    if (*text == '\n') put('\r');
    put(*text);
  }
}

void console_write_u32(std::uint32_t value) {
  char buf[11];
  int i = 10;
  buf[i] = '\0';
  do {
    buf[--i] = static_cast<char>('0' + value % 10u);
    value /= 10u;
  } while (value != 0u && i > 0);
  console_write(&buf[i]);
}

void console_write_i32(std::int32_t value) {
  if (value < 0) {
    console_write("-");
    console_write_u32(0u - static_cast<std::uint32_t>(value));
  } else {
    console_write_u32(static_cast<std::uint32_t>(value));
  }
}

void console_write_hex32(std::uint32_t value) {
  char buf[11] = {'0', 'x'};
  for (int i = 0; i < 8; ++i) {
    const unsigned nibble = (value >> (28 - 4 * i)) & 0xFu;
    buf[2 + i] = static_cast<char>(nibble < 10u ? '0' + nibble : 'a' + nibble - 10u);
  }
  buf[10] = '\0';
  console_write(buf);
}

}  // namespace bsp
