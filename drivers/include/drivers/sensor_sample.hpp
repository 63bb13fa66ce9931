// Fill the core's per-tick input from the analog snapshot and the boom encoder.
#pragma once

#include "core/board_io.hpp"
#include "drivers/analog_inputs.hpp"
#include "drivers/quad_encoder.hpp"

namespace runbot::drivers {

// false: the ADC gave no consistent snapshot; out keeps its previous analog values (the
// core's sensor-fault logic sees them frozen) and the encoder count is still updated.
inline bool read_sensor_sample(AnalogInputs& analog, QuadEncoder& encoder,
                               core::SensorSample& out, std::uint32_t* sequence = nullptr) {
  AnalogSnapshot s{};
  const bool ok = analog.snapshot(s);
  if (ok) {
    for (int j = 0; j < core::kJointCount; ++j) out.joint_adc[j] = s.joint_adc[j];
    for (int f = 0; f < core::kFootCount; ++f) out.piezo_adc[f] = s.piezo_adc[f];
    out.supply_adc = s.supply_adc;
    if (sequence != nullptr) *sequence = s.sequence;
  }
  out.boom_encoder_count = encoder.count();
  return ok;
}

}  // namespace runbot::drivers
