// STM32F405 general-purpose and advanced timer register block (RM0090 sections 14.4,
// 17.4, 18.4): one layout for TIM1..TIM5 and TIM8 (the advanced ones use RCR and BDTR).
#pragma once

#include <cstddef>
#include <cstdint>

#include "bsp/mmio.hpp"

namespace bsp::tim {

struct TimRegs {
  Reg CR1;    // 0x00
  Reg CR2;    // 0x04
  Reg SMCR;   // 0x08
  Reg DIER;   // 0x0C
  Reg SR;     // 0x10
  Reg EGR;    // 0x14
  Reg CCMR1;  // 0x18
  Reg CCMR2;  // 0x1C
  Reg CCER;   // 0x20
  Reg CNT;    // 0x24
  Reg PSC;    // 0x28
  Reg ARR;    // 0x2C
  Reg RCR;    // 0x30 (TIM1/TIM8)
  Reg CCR[4]; // 0x34..0x40
  Reg BDTR;   // 0x44 (TIM1/TIM8)
  Reg DCR;    // 0x48
  Reg DMAR;   // 0x4C
};
static_assert(offsetof(TimRegs, CNT) == 0x24, "RM0090 TIMx_CNT offset");
static_assert(offsetof(TimRegs, CCR) == 0x34, "RM0090 TIMx_CCR1 offset");
static_assert(offsetof(TimRegs, BDTR) == 0x44, "RM0090 TIMx_BDTR offset");

inline constexpr std::uintptr_t kTim2Base = 0x40000000u;  // 32-bit: the instruction counter
inline constexpr std::uintptr_t kTim3Base = 0x40000400u;
inline constexpr std::uintptr_t kTim4Base = 0x40000800u;
inline constexpr std::uintptr_t kTim8Base = 0x40010400u;
inline TimRegs& tim2() { return block_at<TimRegs>(kTim2Base); }
inline TimRegs& tim3() { return block_at<TimRegs>(kTim3Base); }
inline TimRegs& tim4() { return block_at<TimRegs>(kTim4Base); }
inline TimRegs& tim8() { return block_at<TimRegs>(kTim8Base); }

// CR1
inline constexpr std::uint32_t kCr1Cen = 1u << 0;
inline constexpr std::uint32_t kCr1Arpe = 1u << 7;
// CR2: master mode selection
inline constexpr std::uint32_t kCr2MmsUpdate = 2u << 4;  // TRGO on update event
// SMCR: slave mode
inline constexpr std::uint32_t kSmcrSmsEncoder3 = 3u;  // count on both TI1 and TI2 edges (x4)
// EGR
inline constexpr std::uint32_t kEgrUg = 1u << 0;
// CCMRx, per channel byte: output compare mode and preload; input capture select/filter
inline constexpr std::uint32_t kOcmPwm1 = 6u << 4;
inline constexpr std::uint32_t kOcPreload = 1u << 3;
inline constexpr std::uint32_t kCcsInputTi = 1u;       // CCxS = 01: ICx mapped on TIx
inline constexpr unsigned kIcFilterShift = 4u;
// CCER: enable bit of channel n (0-based) at 4n
inline constexpr std::uint32_t ccer_enable(unsigned channel) { return 1u << (4u * channel); }
inline constexpr std::uint32_t ccer_polarity(unsigned channel) { return 2u << (4u * channel); }
// BDTR
inline constexpr std::uint32_t kBdtrMoe = 1u << 15;  // main output enable (advanced timers)
inline constexpr std::uint32_t kBdtrOssi = 1u << 10;

}  // namespace bsp::tim
