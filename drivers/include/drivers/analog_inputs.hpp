// drivers::AnalogInputs: one consistent snapshot of every analog sensor of the board (the
// four joint potentiometers, the two foot piezos, the motor supply divider), raw 12-bit
// counts in the order of core::SensorSample. Implemented by the STM32 ADC+DMA driver, by
// the emulator's synthetic gait, and by a RAM fake in tests.
#pragma once

#include <cstdint>

#include "core/board_io.hpp"

namespace runbot::drivers {

struct AnalogSnapshot {
  std::uint16_t joint_adc[core::kJointCount];  // hip_left, knee_left, hip_right, knee_right
  std::uint16_t piezo_adc[core::kFootCount];   // left, right
  std::uint16_t supply_adc;
  // Counts completed conversion blocks; the same value twice in a row means nothing new
  // was measured since (a stalled ADC or DMA): the caller can flag stale sensors.
  std::uint32_t sequence;
};

class AnalogInputs {
 public:
  // Fills out with the newest complete, consistent set of conversions. false: no
  // consistent snapshot could be taken (out unchanged); the caller treats it as a fault.
  // Called from the control tick (one caller).
  virtual bool snapshot(AnalogSnapshot& out) = 0;

 protected:
  ~AnalogInputs() = default;
};

}  // namespace runbot::drivers
