// STM32F405 ADC register block (RM0090 section 13.13) and the common registers.
#pragma once

#include <cstddef>
#include <cstdint>

#include "bsp/mmio.hpp"

namespace bsp::adc {

struct AdcRegs {
  Reg SR;      // 0x00
  Reg CR1;     // 0x04
  Reg CR2;     // 0x08
  Reg SMPR1;   // 0x0C sample time, channels 10..18
  Reg SMPR2;   // 0x10 sample time, channels 0..9
  Reg JOFR[4]; // 0x14
  Reg HTR;     // 0x24
  Reg LTR;     // 0x28
  Reg SQR1;    // 0x2C sequence length L and SQ13..16
  Reg SQR2;    // 0x30 SQ7..12
  Reg SQR3;    // 0x34 SQ1..6
  Reg JSQR;    // 0x38
  Reg JDR[4];  // 0x3C
  Reg DR;      // 0x4C
};
static_assert(offsetof(AdcRegs, SQR1) == 0x2C, "RM0090 ADC_SQR1 offset");
static_assert(offsetof(AdcRegs, DR) == 0x4C, "RM0090 ADC_DR offset");

struct AdcCommonRegs {  // ADC base + 0x300
  Reg CSR;
  Reg CCR;
  Reg CDR;
};

inline constexpr std::uintptr_t kAdc1Base = 0x40012000u;
inline constexpr std::uintptr_t kAdcCommonBase = 0x40012300u;
inline AdcRegs& adc1() { return block_at<AdcRegs>(kAdc1Base); }
inline AdcCommonRegs& common() { return block_at<AdcCommonRegs>(kAdcCommonBase); }
inline constexpr std::uintptr_t kAdc1DrAddress = kAdc1Base + 0x4Cu;

// SR
inline constexpr std::uint32_t kSrEoc = 1u << 1;
inline constexpr std::uint32_t kSrOvr = 1u << 5;
// CR1
inline constexpr std::uint32_t kCr1Scan = 1u << 8;
inline constexpr std::uint32_t kCr1Res12Bit = 0u << 24;
// CR2
inline constexpr std::uint32_t kCr2Adon = 1u << 0;
inline constexpr std::uint32_t kCr2Dma = 1u << 8;
inline constexpr std::uint32_t kCr2Dds = 1u << 9;  // keep issuing DMA requests (circular)
inline constexpr unsigned kCr2ExtselShift = 24u;
inline constexpr std::uint32_t kExtselTim3Trgo = 0x8u;  // RM0090 table: 1000 = TIM3_TRGO
inline constexpr std::uint32_t kCr2ExtenRising = 1u << 28;
// CCR
inline constexpr unsigned kCcrAdcpreShift = 16u;  // 00 /2, 01 /4, 10 /6, 11 /8 of PCLK2

// Sample time codes (SMPx, 3 bits): 3, 15, 28, 56, 84, 112, 144, 480 ADC clock cycles.
inline constexpr std::uint32_t kSampleCycles[8] = {3u, 15u, 28u, 56u, 84u, 112u, 144u, 480u};
inline constexpr std::uint32_t kConversionCycles12Bit = 12u;

}  // namespace bsp::adc
