// Everything the ISR needs, in integer fixed point, derived once per parameter change in
// the main loop by compile_config (floats and exp() happen there, never in the tick).
#pragma once

#include <cstdint>

#include "core/board_io.hpp"
#include "core/fixed_point.hpp"
#include "core/network.hpp"

namespace runbot::core {

class ParamSet;

// Sensor neuron i writes slot i (both networks list their 12 sensor neurons in slot order,
// checked where the tables are defined); leaky neuron i writes slot leaky_first_slot + i.
struct SensorNeuronConfig {
  std::uint8_t input;
  q16_t alpha_signed;  // sign * alpha, Q16.16 per input unit
  q16_t theta;         // Q16.16, input unit (deg or V)
};

// Synapses of leaky neuron i follow those of neuron i-1 in ControllerConfig::synapses.
struct LeakyNeuronConfig {
  std::uint8_t synapse_count;
  q16_t theta;
  std::int32_t k_q31;  // 1 - exp(-dt/tau) in Q0.31 (exact discretisation of eq.2.1/3.3)
  q16_t u_rest;        // relative output: u at y = 0 (the ISR's own logistic of -theta); else 0
};

struct SynapseConfig {
  std::uint8_t source;
  q16_t weight;  // signed, Q16.16
};

// angle = offset + counts * gain; a reversed potentiometer (angle from 4095 - counts) is
// folded in by compile_config: gain < 0 and offset + 4095 * |gain|.
struct JointCalibration {
  q16_t offset_deg;       // angle at 0 counts
  std::int32_t gain_q24;  // deg per count, Q8.24, signed
};

struct JointActuation {
  // direct drive (eq.3.5 / 2.9): mV = gain_e * u_E + gain_f * u_F, gains signed, mV in Q24.8
  std::int32_t gain_e_mv_q8;
  std::int32_t gain_f_mv_q8;
  // muscle (eqs.4.2-4.4 realised by eq.4.12, restoring sign, see muscle.hpp):
  q16_t beta;            // N*m/rad
  q16_t gamma;
  q16_t alpha;           // deg*N*m/rad
  q16_t l0_deg;
  q16_t ks;              // Ra/(n k2) * pi/180: volts per (N*m/rad * deg), Q16.16
  std::int32_t kd_q24;   // (Ra(delta-kf)/(n k2) - n k3) * pi/180: volts per deg/s, Q8.24
  std::int8_t polarity;  // +1, or -1 when the motor is reversed
  std::int32_t limit_mv; // |commanded voltage| limit
};

// Boom counts per tick above this are clamped (at 1 kHz, 4096 counts/rev and a 1 m boom
// that is 24.5 m/s, RunBot walks below 1 m/s): keeps the speed arithmetic in 32 bits.
inline constexpr std::int32_t kBoomMaxCountsPerTickConfig = 16;

struct ControllerConfig {
  NetworkKind network;
  Actuation actuation;
  OutputForm output_form;
  std::uint8_t sensor_count;
  std::uint8_t leaky_count;
  std::uint8_t leaky_first_slot;
  std::uint8_t synapse_count;
  SensorNeuronConfig sensors[kMaxSensorNeurons];
  LeakyNeuronConfig leaky[kMaxLeakyNeurons];
  SynapseConfig synapses[kMaxSynapses];
  JointActuation joints[kJointCount];

  // calibration and safety
  JointCalibration joint_cal[kJointCount];
  q16_t piezo_offset_v[kFootCount];
  std::int32_t piezo_gain_q24[kFootCount];  // V per count, Q8.24
  std::int32_t supply_gain_q24;             // V per count, Q8.24
  // pot/piezo rails from cal.rail_margin_counts (m), precomputed for the tick: a reading is
  // valid when m < raw < 4095 - m, i.e. (unsigned)(raw - (m + 1)) < 4095 - 2 m - 1
  std::int32_t rail_valid_first;    // m + 1
  std::uint32_t rail_valid_span;    // 4095 - 2 m - 1
  std::int32_t rail_high;           // 4095 - m: a piezo at or above it is at the top rail
  std::uint32_t piezo_stuck_ticks;
  q16_t supply_undervoltage_v;  // 0 = check disabled

  // joint velocity estimate for the muscle law: v += k (dphi * rate - v)
  std::int32_t tick_rate_hz;
  std::int32_t velocity_k_q24;
  // boom speed at the robot: v += k (dcount * (2 pi L / cpr) * rate - v)
  q16_t boom_mps_per_count_q16;  // m/s for one encoder count per tick, Q16.16
  std::int32_t boom_k_q31;        // filter gain 1 - exp(-dt/tau), Q0.31

  std::uint32_t config_fault_bits;  // kFaultPriorityRules when section 3.3.1 rules are broken
};

// Main loop: turn the float parameters into the ISR's constants. Deterministic; uses
// only the values in params (the eq.4.1 option and Theta_A = Theta_ES,h + offset are
// resolved here).
ControllerConfig compile_config(const ParamSet& params);


}  // namespace runbot::core
