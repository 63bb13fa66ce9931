#include "core/faults.hpp"

namespace runbot::core {

const char* fault_bit_name(std::uint32_t single_bit) {
  switch (single_bit) {
    case kFaultPotRailHipLeft: return "pot_rail_hip_left";
    case kFaultPotRailKneeLeft: return "pot_rail_knee_left";
    case kFaultPotRailHipRight: return "pot_rail_hip_right";
    case kFaultPotRailKneeRight: return "pot_rail_knee_right";
    case kFaultPiezoStuckLeft: return "piezo_stuck_left";
    case kFaultPiezoStuckRight: return "piezo_stuck_right";
    case kFaultSupplyLow: return "supply_low";
    case kFaultPriorityRules: return "priority_rules_broken";
    default: return nullptr;
  }
}

}  // namespace runbot::core
