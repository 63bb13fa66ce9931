// Helpers shared by the core's unit tests: sensor samples from physical values through the
// inverse of the DEFAULT calibration (the same mapping the simulator uses).
#pragma once

#include <cmath>
#include <cstdint>

#include "core/board_io.hpp"
#include "core/parameters.hpp"

namespace runbot::core::testing {

inline std::uint16_t clamp_counts(double c) {
  if (c < 0.0) c = 0.0;
  if (c > 4095.0) c = 4095.0;
  return static_cast<std::uint16_t>(std::lround(c));
}
// default calibration: 0..4095 counts = 0..270 deg, 3.3 V / 4095 per count, supply x11
inline std::uint16_t angle_to_counts(double deg) { return clamp_counts(deg * 4095.0 / 270.0); }
inline std::uint16_t piezo_to_counts(double v) { return clamp_counts(v * 4095.0 / 3.3); }
inline std::uint16_t supply_to_counts(double v) { return clamp_counts(v * 4095.0 / (3.3 * 11.0)); }

inline SensorSample make_sample(double hip_l, double knee_l, double hip_r, double knee_r, double piezo_l,
                                double piezo_r, double supply_v = 12.0, std::int32_t boom = 0) {
  SensorSample s{};
  s.joint_adc[0] = angle_to_counts(hip_l);
  s.joint_adc[1] = angle_to_counts(knee_l);
  s.joint_adc[2] = angle_to_counts(hip_r);
  s.joint_adc[3] = angle_to_counts(knee_r);
  s.piezo_adc[0] = piezo_to_counts(piezo_l);
  s.piezo_adc[1] = piezo_to_counts(piezo_r);
  s.supply_adc = supply_to_counts(supply_v);
  s.boom_encoder_count = boom;
  return s;
}

inline double logistic(double x) { return 1.0 / (1.0 + std::exp(-x)); }

// The thesis's own values where the table's defaults are the simulator's tuned ones
// (absolute output eq. 3.4, Theta_ES,h = 110, G_M,h = 2.5): the hand-computed points of
// the kernel tests are worked out for these.
inline ParamSet thesis_params() {
  ParamSet p;
  (void)p.set(ParamId::control_output_form, 0.0f, false);
  (void)p.set(ParamId::hip_theta_es_deg, 110.0f, false);
  (void)p.set(ParamId::hip_gain, 2.5f, false);
  return p;
}

}  // namespace runbot::core::testing
