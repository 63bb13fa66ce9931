// STM32F405 independent watchdog (RM0090 section 21.4), clocked by the ~32 kHz LSI.
#pragma once

#include <cstddef>
#include <cstdint>

#include "bsp/mmio.hpp"

namespace bsp::iwdg {

struct IwdgRegs {
  Reg KR;   // 0x00 key
  Reg PR;   // 0x04 prescaler: 0 -> /4 ... 6 -> /256
  Reg RLR;  // 0x08 reload, 12 bits
  Reg SR;   // 0x0C PVU/RVU: an update of PR/RLR is still in progress
};
static_assert(offsetof(IwdgRegs, SR) == 0x0C, "RM0090 IWDG_SR offset");

inline constexpr std::uintptr_t kBase = 0x40003000u;
inline IwdgRegs& regs() { return block_at<IwdgRegs>(kBase); }

inline constexpr std::uint32_t kKeyStart = 0xCCCCu;
inline constexpr std::uint32_t kKeyReload = 0xAAAAu;
inline constexpr std::uint32_t kKeyUnlock = 0x5555u;
inline constexpr std::uint32_t kSrPvu = 1u << 0;
inline constexpr std::uint32_t kSrRvu = 1u << 1;
inline constexpr std::uint32_t kRlrMax = 0xFFFu;
inline constexpr std::uint32_t kPrMax = 6u;
inline constexpr std::uint32_t kLsiNominalHz = 32000u;  // datasheet: 17..47 kHz

}  // namespace bsp::iwdg
