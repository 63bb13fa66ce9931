// STM32F405 GPIO port register block (RM0090 section 8.4).
#pragma once

#include <cstddef>
#include <cstdint>

#include "bsp/mmio.hpp"

namespace bsp::gpio {

struct GpioRegs {
  Reg MODER;    // 0x00 2 bits per pin: 00 input, 01 output, 10 alternate, 11 analog
  Reg OTYPER;   // 0x04
  Reg OSPEEDR;  // 0x08
  Reg PUPDR;    // 0x0C 01 pull-up, 10 pull-down
  Reg IDR;      // 0x10
  Reg ODR;      // 0x14
  Reg BSRR;     // 0x18 low half sets, high half resets, atomically
  Reg LCKR;     // 0x1C
  Reg AFR[2];   // 0x20 pins 0..7, 0x24 pins 8..15
};
static_assert(offsetof(GpioRegs, BSRR) == 0x18, "RM0090 GPIOx_BSRR offset");
static_assert(offsetof(GpioRegs, AFR) == 0x20, "RM0090 GPIOx_AFRL offset");

inline constexpr std::uintptr_t kGpioABase = 0x40020000u;
inline constexpr std::uintptr_t kPortStride = 0x400u;
inline GpioRegs& port(unsigned index) {  // 0 = A, 1 = B, 2 = C ...
  return block_at<GpioRegs>(kGpioABase + kPortStride * index);
}

enum class Mode : std::uint32_t { input = 0u, output = 1u, alternate = 2u, analog = 3u };
enum class Pull : std::uint32_t { none = 0u, up = 1u, down = 2u };

// Read-modify-write helpers for configuration (boot time, not the ISR path).
inline void set_mode(GpioRegs& g, unsigned pin, Mode m) {
  g.MODER = (g.MODER & ~(3u << (2u * pin))) | (static_cast<std::uint32_t>(m) << (2u * pin));
}
inline void set_pull(GpioRegs& g, unsigned pin, Pull p) {
  g.PUPDR = (g.PUPDR & ~(3u << (2u * pin))) | (static_cast<std::uint32_t>(p) << (2u * pin));
}
inline void set_speed_high(GpioRegs& g, unsigned pin) {
  g.OSPEEDR = (g.OSPEEDR & ~(3u << (2u * pin))) | (2u << (2u * pin));
}
inline void set_alternate(GpioRegs& g, unsigned pin, unsigned af) {
  const unsigned reg = pin / 8u;
  const unsigned shift = 4u * (pin % 8u);
  g.AFR[reg] = (g.AFR[reg] & ~(0xFu << shift)) | ((af & 0xFu) << shift);
  set_mode(g, pin, Mode::alternate);
}

}  // namespace bsp::gpio
