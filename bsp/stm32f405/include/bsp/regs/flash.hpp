// STM32F405 embedded flash interface (RM0090 section 3.9) and the sector map.
#pragma once

#include <cstddef>
#include <cstdint>

#include "bsp/mmio.hpp"

namespace bsp::flash {

struct FlashRegs {
  Reg ACR;      // 0x00 latency, prefetch, caches
  Reg KEYR;     // 0x04
  Reg OPTKEYR;  // 0x08
  Reg SR;       // 0x0C
  Reg CR;       // 0x10
  Reg OPTCR;    // 0x14
};
static_assert(offsetof(FlashRegs, CR) == 0x10, "RM0090 FLASH_CR offset");

inline constexpr std::uintptr_t kBase = 0x40023C00u;
inline FlashRegs& regs() { return block_at<FlashRegs>(kBase); }

inline constexpr std::uint32_t kKey1 = 0x45670123u;
inline constexpr std::uint32_t kKey2 = 0xCDEF89ABu;
// ACR
inline constexpr std::uint32_t kAcrLatency5 = 5u;  // 5 wait states: 150-168 MHz at 2.7-3.6 V
inline constexpr std::uint32_t kAcrPrften = 1u << 8;
inline constexpr std::uint32_t kAcrIcen = 1u << 9;
inline constexpr std::uint32_t kAcrDcen = 1u << 10;
inline constexpr std::uint32_t kAcrDcrst = 1u << 12;
// SR
inline constexpr std::uint32_t kSrEop = 1u << 0;
inline constexpr std::uint32_t kSrOperr = 1u << 1;
inline constexpr std::uint32_t kSrWrperr = 1u << 4;
inline constexpr std::uint32_t kSrPgaerr = 1u << 5;
inline constexpr std::uint32_t kSrPgperr = 1u << 6;
inline constexpr std::uint32_t kSrPgserr = 1u << 7;
inline constexpr std::uint32_t kSrBsy = 1u << 16;
inline constexpr std::uint32_t kSrErrors =
    kSrOperr | kSrWrperr | kSrPgaerr | kSrPgperr | kSrPgserr;
// CR
inline constexpr std::uint32_t kCrPg = 1u << 0;
inline constexpr std::uint32_t kCrSer = 1u << 1;
inline constexpr unsigned kCrSnbShift = 3u;
inline constexpr std::uint32_t kCrSnbMask = 0xFu << kCrSnbShift;
inline constexpr std::uint32_t kCrPsizeX32 = 2u << 8;  // 32-bit parallelism (2.7..3.6 V)
inline constexpr std::uint32_t kCrStrt = 1u << 16;
inline constexpr std::uint32_t kCrLock = 1u << 31;

// Sector map of the 1 MiB part: 4 x 16 KiB, 1 x 64 KiB, 7 x 128 KiB.
inline constexpr std::uintptr_t sector_address(unsigned sector) {
  return sector < 4u   ? 0x08000000u + 0x4000u * sector
         : sector == 4 ? 0x08010000u
                       : 0x08020000u + 0x20000u * (sector - 5u);
}
inline constexpr std::uint32_t sector_size(unsigned sector) {
  return sector < 4u ? 0x4000u : sector == 4 ? 0x10000u : 0x20000u;
}

}  // namespace bsp::flash
