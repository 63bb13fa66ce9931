// The few words that survive a reset in no-init RAM (.noinit, never zeroed at boot):
// a fault record, a requested-reset marker and a boot counter. A magic and a check word
// tell a warm reset (valid) from a power-on (RAM content random).
#pragma once

#include <cstdint>

#include "bsp/boot.hpp"

namespace bsp::detail {

struct NoInitArea {
  std::uint32_t magic;
  std::uint32_t boot_count;
  std::uint32_t software_reset_requested;  // kSoftwareResetMarker when system_reset() ran
  FaultRecord fault;
  std::uint32_t check;                     // ~magic ^ boot_count: catches random RAM
};

inline constexpr std::uint32_t kNoInitMagic = 0x52554E42u;          // "RUNB"
inline constexpr std::uint32_t kSoftwareResetMarker = 0x53525354u;  // "SRST"

NoInitArea& noinit_area();

}  // namespace bsp::detail
