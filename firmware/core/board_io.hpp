// The plain data that crosses the core's boundary once per control tick: what the
// board's converters measured (in, raw counts) and what the H-bridges should apply
// (out). Drivers fill SensorSample on the robot; the simulator fills it on the host.
#pragma once

#include <cstdint>

namespace runbot::core {

// Joint order everywhere (arrays, telemetry, parameter names).
enum class Joint : std::uint8_t { hip_left = 0, knee_left = 1, hip_right = 2, knee_right = 3 };
inline constexpr int kJointCount = 4;
inline constexpr int kFootCount = 2;  // 0 = left, 1 = right

// One consistent snapshot of every sensor, as the ADC and the encoder see it.
struct SensorSample {
  std::uint16_t joint_adc[kJointCount];  // potentiometers, 12-bit counts (0..4095)
  std::uint16_t piezo_adc[kFootCount];   // foot piezo conditioning output, 12-bit counts
  std::uint16_t supply_adc;              // motor supply through its divider, 12-bit counts
  std::int32_t boom_encoder_count;       // quadrature count of the boom's central axis (wraps)
};

}  // namespace runbot::core
