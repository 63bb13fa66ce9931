// STM32F405 USART register block (RM0090 section 30.6). Offsets are checked below so a
// fake register file in host tests has the same layout as the part.
#pragma once

#include <cstddef>
#include <cstdint>

#include "bsp/mmio.hpp"

namespace bsp::usart {

struct UsartRegs {
  Reg SR;    // 0x00 status
  Reg DR;    // 0x04 data
  Reg BRR;   // 0x08 baud rate
  Reg CR1;   // 0x0C
  Reg CR2;   // 0x10
  Reg CR3;   // 0x14
  Reg GTPR;  // 0x18
};
static_assert(offsetof(UsartRegs, CR1) == 0x0C, "RM0090 USART_CR1 offset");
static_assert(offsetof(UsartRegs, GTPR) == 0x18, "RM0090 USART_GTPR offset");

inline constexpr std::uintptr_t kUsart1Base = 0x40011000u;
inline constexpr unsigned kUsart1Irq = 37u;
inline UsartRegs& usart1() { return block_at<UsartRegs>(kUsart1Base); }

// SR
inline constexpr std::uint32_t kSrPe = 1u << 0;
inline constexpr std::uint32_t kSrFe = 1u << 1;
inline constexpr std::uint32_t kSrNf = 1u << 2;
inline constexpr std::uint32_t kSrOre = 1u << 3;
inline constexpr std::uint32_t kSrIdle = 1u << 4;
inline constexpr std::uint32_t kSrRxne = 1u << 5;
inline constexpr std::uint32_t kSrTc = 1u << 6;
inline constexpr std::uint32_t kSrTxe = 1u << 7;
// CR1
inline constexpr std::uint32_t kCr1Re = 1u << 2;
inline constexpr std::uint32_t kCr1Te = 1u << 3;
inline constexpr std::uint32_t kCr1IdleIe = 1u << 4;
inline constexpr std::uint32_t kCr1RxneIe = 1u << 5;
inline constexpr std::uint32_t kCr1TcIe = 1u << 6;
inline constexpr std::uint32_t kCr1TxeIe = 1u << 7;
inline constexpr std::uint32_t kCr1Ue = 1u << 13;
inline constexpr std::uint32_t kCr1Over8 = 1u << 15;
// CR3
inline constexpr std::uint32_t kCr3Eie = 1u << 0;
inline constexpr std::uint32_t kCr3Dmar = 1u << 6;
inline constexpr std::uint32_t kCr3Dmat = 1u << 7;

}  // namespace bsp::usart
