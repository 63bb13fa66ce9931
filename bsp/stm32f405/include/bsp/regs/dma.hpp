// STM32F405 DMA controller register block (RM0090 section 10.5): four interrupt
// status/clear words, then eight streams of six words each.
#pragma once

#include <cstddef>
#include <cstdint>

#include "bsp/mmio.hpp"

namespace bsp::dma {

struct StreamRegs {
  Reg CR;    // +0x00 configuration
  Reg NDTR;  // +0x04 items left in the current buffer
  Reg PAR;   // +0x08 peripheral address
  Reg M0AR;  // +0x0C memory 0 address
  Reg M1AR;  // +0x10 memory 1 address (double-buffer mode)
  Reg FCR;   // +0x14 FIFO control
};

struct DmaRegs {
  Reg LISR;   // 0x00 streams 0..3 flags
  Reg HISR;   // 0x04 streams 4..7 flags
  Reg LIFCR;  // 0x08 write 1 to clear (0..3)
  Reg HIFCR;  // 0x0C write 1 to clear (4..7)
  StreamRegs S[8];
};
static_assert(offsetof(DmaRegs, S) == 0x10, "RM0090 DMA_S0CR offset");
static_assert(sizeof(StreamRegs) == 0x18, "RM0090 DMA stream stride");

inline constexpr std::uintptr_t kDma2Base = 0x40026400u;
inline DmaRegs& dma2() { return block_at<DmaRegs>(kDma2Base); }

// SxCR
inline constexpr std::uint32_t kCrEn = 1u << 0;
inline constexpr std::uint32_t kCrTeie = 1u << 2;
inline constexpr std::uint32_t kCrHtie = 1u << 3;
inline constexpr std::uint32_t kCrTcie = 1u << 4;
inline constexpr std::uint32_t kCrDirPeriphToMem = 0u << 6;
inline constexpr std::uint32_t kCrCirc = 1u << 8;
inline constexpr std::uint32_t kCrMinc = 1u << 10;
inline constexpr std::uint32_t kCrPsize16 = 1u << 11;
inline constexpr std::uint32_t kCrMsize16 = 1u << 13;
inline constexpr std::uint32_t kCrPlHigh = 2u << 16;
inline constexpr std::uint32_t kCrPlVeryHigh = 3u << 16;
inline constexpr std::uint32_t kCrDbm = 1u << 18;
inline constexpr std::uint32_t kCrCt = 1u << 19;  // 1: the stream is filling M1AR now
inline constexpr unsigned kCrChselShift = 25u;
inline constexpr std::uint32_t chsel(unsigned channel) { return (channel & 7u) << kCrChselShift; }

// Flag bits of one stream inside LISR/HISR (and the same positions in LIFCR/HIFCR):
// streams 0/4 at bit 0, 1/5 at bit 6, 2/6 at bit 16, 3/7 at bit 22.
inline constexpr unsigned flag_shift(unsigned stream) {
  constexpr unsigned kShift[4] = {0u, 6u, 16u, 22u};
  return kShift[stream & 3u];
}
inline constexpr std::uint32_t kFlagFe = 1u << 0;
inline constexpr std::uint32_t kFlagDme = 1u << 2;
inline constexpr std::uint32_t kFlagTe = 1u << 3;
inline constexpr std::uint32_t kFlagHt = 1u << 4;
inline constexpr std::uint32_t kFlagTc = 1u << 5;
inline constexpr std::uint32_t kFlagAll = kFlagFe | kFlagDme | kFlagTe | kFlagHt | kFlagTc;

}  // namespace bsp::dma
