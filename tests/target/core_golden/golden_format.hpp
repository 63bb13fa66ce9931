// Golden vectors of the controller tick: shared by the host generator
// (tests/unit/core/golden_gen.cpp), the host check that the checked-in vectors still match
// the code (unit_core_golden), and the on-target replay in QEMU (target_core_golden),
// which must reproduce every tick bit for bit. Freestanding (no heap, no iostream).
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/controller.hpp"
#include "core/crc.hpp"
#include "core/parameters.hpp"

namespace runbot::golden {

struct Scenario {
  const char* name;
  std::uint8_t network;      // control.network
  std::uint8_t actuation;    // control.actuation
  std::uint8_t output_form;  // control.output_form
  float theta_m;             // motor.theta_m
  std::uint16_t arm_at_tick; // set_armed(true) before this tick
  std::uint32_t seed;        // of the host's random trace
  std::uint16_t first_vector;
  std::uint16_t vector_count;
};

struct Vector {
  core::SensorSample in;
  std::uint32_t digest;  // CRC-32 over every field of the TickOutput (tick_output_digest)
};

inline bool scenario_params(const Scenario& s, core::ParamSet& p) {
  p.reset_to_defaults();
  return p.set(core::ParamId::control_network, static_cast<float>(s.network), false) == core::SetStatus::ok &&
         p.set(core::ParamId::control_actuation, static_cast<float>(s.actuation), false) == core::SetStatus::ok &&
         p.set(core::ParamId::control_output_form, static_cast<float>(s.output_form), false) == core::SetStatus::ok &&
         p.set(core::ParamId::motor_theta_m, s.theta_m, false) == core::SetStatus::ok;
}

namespace detail {
inline std::uint32_t add_i32(std::uint32_t state, std::int32_t v) {
  const auto u = static_cast<std::uint32_t>(v);
  const std::uint8_t b[4] = {static_cast<std::uint8_t>(u), static_cast<std::uint8_t>(u >> 8),
                             static_cast<std::uint8_t>(u >> 16), static_cast<std::uint8_t>(u >> 24)};
  return core::crc32_update(state, b, 4);
}
template <std::size_t N>
std::uint32_t add_array(std::uint32_t state, const std::int32_t (&a)[N]) {
  for (std::size_t i = 0; i < N; ++i) state = add_i32(state, a[i]);
  return state;
}
}  // namespace detail

// Field by field (little-endian bytes), so struct padding never enters the digest.
inline std::uint32_t tick_output_digest(const core::TickOutput& o) {
  using namespace detail;
  std::uint32_t s = core::crc32_begin();
  s = add_array(s, o.joint_voltage_mv);
  s = add_array(s, o.joint_voltage_request_mv);
  s = add_array(s, o.joint_angle_deg);
  s = add_array(s, o.joint_velocity_dps_q8);
  s = add_array(s, o.piezo_v);
  s = add_i32(s, o.supply_v);
  s = add_i32(s, o.boom_speed_mps);
  s = add_array(s, o.neuron);
  s = add_array(s, o.membrane);
  s = add_i32(s, static_cast<std::int32_t>(o.fault_bits));
  s = add_i32(s, static_cast<std::int32_t>(o.tick_count));
  s = add_i32(s, o.armed ? 1 : 0);
  return core::crc32_finish(s);
}

}  // namespace runbot::golden
