// Named fault bits of TickOutput::fault_bits. Sensor and supply faults force every joint
// voltage to 0 in that tick (non-latching: the bits describe this tick; the app counts and
// latches). Config-level flags are reported but change nothing.
#pragma once

#include <cstdint>

namespace runbot::core {

enum FaultBit : std::uint32_t {
  kFaultPotRailHipLeft = 1u << 0,    // potentiometer within the rail margin of 0 or 4095
  kFaultPotRailKneeLeft = 1u << 1,
  kFaultPotRailHipRight = 1u << 2,
  kFaultPotRailKneeRight = 1u << 3,
  kFaultPiezoStuckLeft = 1u << 4,    // piezo at the top rail for safety.piezo_stuck_ticks
  kFaultPiezoStuckRight = 1u << 5,
  kFaultSupplyLow = 1u << 6,         // supply below safety.supply_undervoltage_v
  kFaultPriorityRules = 1u << 7,     // config breaks a priority rule of section 3.3.1 (flag only)
};

inline constexpr std::uint32_t kFaultPotRailAny = 0x0Fu;
// Faults that zero the outputs.
inline constexpr std::uint32_t kFaultsThatZeroOutputs = 0x7Fu;

constexpr std::uint32_t pot_rail_fault_bit(int joint) { return 1u << joint; }
constexpr std::uint32_t piezo_stuck_fault_bit(int foot) { return 1u << (4 + foot); }

// Short names for logs and CSV ("pot_rail_hip_left", ...); nullptr for an unknown bit.
const char* fault_bit_name(std::uint32_t single_bit);

}  // namespace runbot::core
