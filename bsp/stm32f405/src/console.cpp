// Polled USART1 console (RM0090 30.6). Each byte waits for TXE a bounded number of polls,
// so a dead or unclocked UART loses text instead of hanging the boot.
#include "bsp/console.hpp"

#include "bsp/mmio.hpp"
#include "bsp/rcc.hpp"

namespace bsp {

namespace {

struct UsartRegs {  // 0x40011000 (USART1)
  Reg SR, DR, BRR, CR1, CR2, CR3, GTPR;
};
struct GpioRegs {   // 0x40020000 (GPIOA)
  Reg MODER, OTYPER, OSPEEDR, PUPDR, IDR, ODR, BSRR, LCKR, AFR[2];
};

constexpr std::uintptr_t kUsart1 = 0x40011000u;
constexpr std::uintptr_t kGpioA = 0x40020000u;
constexpr std::uint32_t kSrTxe = 1u << 7;
constexpr std::uint32_t kCr1Ue = 1u << 13;
constexpr std::uint32_t kCr1Te = 1u << 3;
constexpr std::uint32_t kCr1Re = 1u << 2;
constexpr std::uint32_t kTxePolls = 100000u;

UsartRegs& usart() { return block_at<UsartRegs>(kUsart1); }

void put(char c) {
  auto& u = usart();
  for (std::uint32_t i = 0; i < kTxePolls && (u.SR & kSrTxe) == 0u; ++i) {
  }
  u.DR = static_cast<std::uint8_t>(c);
}

}  // namespace

void console_init(const ClockTree& clocks, std::uint32_t baud) {
  auto& rcc = rcc::regs();
  rcc.AHB1ENR = rcc.AHB1ENR | rcc::kAhb1EnGpioA;
  rcc.APB2ENR = rcc.APB2ENR | rcc::kApb2EnUsart1;

  // PA9 (TX), PA10 (RX): alternate function 7, high speed, RX pulled up (idle high).
  auto& gpio = block_at<GpioRegs>(kGpioA);
  gpio.MODER = (gpio.MODER & ~((3u << 18) | (3u << 20))) | (2u << 18) | (2u << 20);
  gpio.OSPEEDR = gpio.OSPEEDR | (3u << 18) | (3u << 20);
  gpio.PUPDR = (gpio.PUPDR & ~(3u << 20)) | (1u << 20);
  gpio.AFR[1] = (gpio.AFR[1] & ~((0xFu << 4) | (0xFu << 8))) | (7u << 4) | (7u << 8);

  // Oversampling by 16: BRR = fPCLK / baud, rounded (mantissa.fraction in 12.4).
  auto& u = usart();
  u.CR1 = 0u;
  u.BRR = (clocks.pclk2_hz + baud / 2u) / baud;
  u.CR1 = kCr1Ue | kCr1Te | kCr1Re;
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
