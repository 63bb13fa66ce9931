// Commanded joint voltage -> H-bridge duty (issue 5 item 3). The core's voltage already
// carries eq. 3.5's signs and the joint's motor polarity (ControllerConfig::polarity, from
// *.motor_reversed): it is applied once, there, and not again here. Integer only (ISR path).
#pragma once

#include <cstdint>

#include "drivers/hbridge.hpp"

namespace runbot::drivers {

// Below this measured supply the duty is 0: dividing by a near-zero supply would ask for
// full duty from a dead battery (the core's safety.supply_undervoltage_v is the policy;
// this is only the guard of the division).
inline constexpr std::int32_t kMinSupplyForDutyMv = 1000;

// duty = V / V_supply, V first clamped to +-voltage_limit_mv (the joint's
// *.voltage_limit_v), the result clamped to [-1, 1]. Q15, rounded to nearest.
constexpr std::int32_t duty_from_voltage(std::int32_t voltage_mv, std::int32_t supply_mv,
                                         std::int32_t voltage_limit_mv) {
  if (supply_mv < kMinSupplyForDutyMv || voltage_limit_mv <= 0) return 0;
  std::int32_t v = voltage_mv;
  if (v > voltage_limit_mv) v = voltage_limit_mv;
  if (v < -voltage_limit_mv) v = -voltage_limit_mv;
  const std::int64_t num = static_cast<std::int64_t>(v) * kDutyOne;
  const std::int64_t half = supply_mv / 2;
  std::int64_t d = (num >= 0 ? num + half : num - half) / supply_mv;
  if (d > kDutyOne) d = kDutyOne;
  if (d < -kDutyOne) d = -kDutyOne;
  return static_cast<std::int32_t>(d);
}

constexpr BridgeCommand drive_command(std::int32_t voltage_mv, std::int32_t supply_mv,
                                      std::int32_t voltage_limit_mv) {
  return BridgeCommand{BridgeMode::drive, duty_from_voltage(voltage_mv, supply_mv, voltage_limit_mv)};
}

// Joint voltage limits in millivolts, from the parameter values in volts (main loop).
inline std::int32_t millivolts_from_volts(float volts) {
  const float mv = volts * 1000.0f;
  return static_cast<std::int32_t>(mv >= 0.0f ? mv + 0.5f : mv - 0.5f);
}

}  // namespace runbot::drivers
