// Where every neuron of either network lives in the controller's arrays (telemetry reads
// them by these indices). Both networks use the same slots; a slot a network does not have
// (the inter-neurons in the RunBot network) stays 0.
#pragma once

#include <cstdint>

#include "core/board_io.hpp"

namespace runbot::core {

enum NeuronSlot : std::uint8_t {
  kSlotES = 0,    // +joint: angle sensor neuron of the extensor reflex (eq.3.1 / eq.2.7)
  kSlotFS = 4,    // +joint: angle sensor neuron of the flexor reflex (eq.3.2 / eq.2.8)
  kSlotA = 8,     // +foot (0 left, 1 right): hip stretch receptor AL, AR (eq.2.3/2.4)
  kSlotG = 10,    // +foot: ground-contact sensor neuron GL, GR (eq.2.5/2.6)
  kSlotEI = 12,   // +joint: extensor inter-neuron (early network only, eq.2.1/2.2)
  kSlotFI = 16,   // +joint: flexor inter-neuron (early network only)
  kSlotEM = 20,   // +joint: extensor motor neuron u_E (eq.3.3/3.4)
  kSlotFM = 24,   // +joint: flexor motor neuron u_F
  kNeuronSlotCount = 28,
};

constexpr std::uint8_t slot(NeuronSlot base, int index) {
  return static_cast<std::uint8_t>(static_cast<int>(base) + index);
}
constexpr int joint_index(Joint j) { return static_cast<int>(j); }

// Inputs a sensor neuron can read (calibrated values, Q16.16).
enum SensorInput : std::uint8_t {
  kInputAngle = 0,            // +joint: joint angle, deg
  kInputPiezoLeftMinusRight = 4,   // V_L - V_R, volts (eq.2.5)
  kInputPiezoRightMinusLeft = 5,   // V_R - V_L, volts (eq.2.6)
  kSensorInputCount = 6,
};

}  // namespace runbot::core
