// STM32F405 reset and clock control (RM0090 section 7.3), the registers the BSP uses.
#pragma once

#include <cstdint>

#include "bsp/mmio.hpp"

namespace bsp::rcc {

struct RccRegs {      // 0x40023800
  Reg CR;             // 0x00
  Reg PLLCFGR;        // 0x04
  Reg CFGR;           // 0x08
  Reg CIR;            // 0x0C
  Reg AHB1RSTR, AHB2RSTR, AHB3RSTR, reserved0;
  Reg APB1RSTR, APB2RSTR, reserved1[2];
  Reg AHB1ENR;        // 0x30
  Reg AHB2ENR, AHB3ENR, reserved2;
  Reg APB1ENR;        // 0x40
  Reg APB2ENR;        // 0x44
  Reg reserved3[2];
  Reg AHB1LPENR, AHB2LPENR, AHB3LPENR, reserved4;
  Reg APB1LPENR, APB2LPENR, reserved5[2];
  Reg BDCR;           // 0x70
  Reg CSR;            // 0x74
};

inline constexpr std::uintptr_t kBase = 0x40023800u;
inline RccRegs& regs() { return block_at<RccRegs>(kBase); }

// CR
inline constexpr std::uint32_t kCrHsiOn = 1u << 0;
inline constexpr std::uint32_t kCrHsiRdy = 1u << 1;
inline constexpr std::uint32_t kCrHseOn = 1u << 16;
inline constexpr std::uint32_t kCrHseRdy = 1u << 17;
inline constexpr std::uint32_t kCrPllOn = 1u << 24;
inline constexpr std::uint32_t kCrPllRdy = 1u << 25;
// CFGR
inline constexpr std::uint32_t kCfgrSwMask = 3u << 0;
inline constexpr std::uint32_t kCfgrSwHsi = 0u;
inline constexpr std::uint32_t kCfgrSwPll = 2u;
inline constexpr std::uint32_t kCfgrSwsMask = 3u << 2;
inline constexpr std::uint32_t kCfgrSwsPll = 2u << 2;
// CSR reset flags
inline constexpr std::uint32_t kCsrRmvf = 1u << 24;
inline constexpr std::uint32_t kCsrBorRstf = 1u << 25;
inline constexpr std::uint32_t kCsrPinRstf = 1u << 26;
inline constexpr std::uint32_t kCsrPorRstf = 1u << 27;
inline constexpr std::uint32_t kCsrSftRstf = 1u << 28;
inline constexpr std::uint32_t kCsrIwdgRstf = 1u << 29;
inline constexpr std::uint32_t kCsrWwdgRstf = 1u << 30;
inline constexpr std::uint32_t kCsrLpwrRstf = 1u << 31;
// Peripheral clock enables (RM0090 7.3.10 AHB1ENR, 7.3.13 APB1ENR, 7.3.14 APB2ENR)
inline constexpr std::uint32_t kAhb1EnGpioA = 1u << 0;
inline constexpr std::uint32_t kAhb1EnGpioB = 1u << 1;
inline constexpr std::uint32_t kAhb1EnGpioC = 1u << 2;
inline constexpr std::uint32_t kAhb1EnDma2 = 1u << 22;
inline constexpr std::uint32_t kApb1EnTim2 = 1u << 0;
inline constexpr std::uint32_t kApb1EnTim3 = 1u << 1;
inline constexpr std::uint32_t kApb1EnTim4 = 1u << 2;
inline constexpr std::uint32_t kApb2EnTim8 = 1u << 1;
inline constexpr std::uint32_t kApb2EnUsart1 = 1u << 4;
inline constexpr std::uint32_t kApb2EnAdc1 = 1u << 8;

}  // namespace bsp::rcc
