// Main loop: float parameters -> the ISR's fixed-point constants.
#include "core/controller_config.hpp"
#include "core/exp_approx.hpp"
#include "core/faults.hpp"
#include "core/logistic.hpp"
#include "core/parameters.hpp"

namespace runbot::core {

namespace {

double value(const ParamSet& p, ParamId id) { return static_cast<double>(effective_param(p, id)); }

bool is_knee(int joint) { return joint == 1 || joint == 3; }

constexpr ParamId kMotorReversed[kJointCount] = {
    ParamId::hip_left_motor_reversed, ParamId::knee_left_motor_reversed,
    ParamId::hip_right_motor_reversed, ParamId::knee_right_motor_reversed};
constexpr ParamId kVoltageLimit[kJointCount] = {
    ParamId::hip_left_voltage_limit_v, ParamId::knee_left_voltage_limit_v,
    ParamId::hip_right_voltage_limit_v, ParamId::knee_right_voltage_limit_v};
constexpr ParamId kCalOffset[kJointCount] = {
    ParamId::cal_hip_left_offset_deg, ParamId::cal_knee_left_offset_deg,
    ParamId::cal_hip_right_offset_deg, ParamId::cal_knee_right_offset_deg};
constexpr ParamId kCalGain[kJointCount] = {
    ParamId::cal_hip_left_gain_deg_per_count, ParamId::cal_knee_left_gain_deg_per_count,
    ParamId::cal_hip_right_gain_deg_per_count, ParamId::cal_knee_right_gain_deg_per_count};
constexpr ParamId kCalReversed[kJointCount] = {
    ParamId::cal_hip_left_reversed, ParamId::cal_knee_left_reversed,
    ParamId::cal_hip_right_reversed, ParamId::cal_knee_right_reversed};

struct MuscleIds {
  ParamId alpha, beta, gamma, delta, l0, ra, n, k2, k3, kf;
};
constexpr MuscleIds kHipMuscle = {
    ParamId::muscle_hip_alpha, ParamId::muscle_hip_beta, ParamId::muscle_hip_gamma,
    ParamId::muscle_hip_delta, ParamId::muscle_hip_l0_deg, ParamId::motor_hip_ra_ohm,
    ParamId::motor_hip_gear_ratio, ParamId::motor_hip_k2_nm_per_a,
    ParamId::motor_hip_k3_v_s_per_rad, ParamId::motor_hip_kf_nm_s_per_rad};
constexpr MuscleIds kKneeMuscle = {
    ParamId::muscle_knee_alpha, ParamId::muscle_knee_beta, ParamId::muscle_knee_gamma,
    ParamId::muscle_knee_delta, ParamId::muscle_knee_l0_deg, ParamId::motor_knee_ra_ohm,
    ParamId::motor_knee_gear_ratio, ParamId::motor_knee_k2_nm_per_a,
    ParamId::motor_knee_k3_v_s_per_rad, ParamId::motor_knee_kf_nm_s_per_rad};

// Exact discretisation of tau dy/dt = -y + x over one tick with x held: y += k (x - y).
double leak_k(double dt_s, double tau_s) { return 1.0 - exp_approx(-dt_s / tau_s); }

}  // namespace

ControllerConfig compile_config(const ParamSet& p) {
  ControllerConfig c{};
  c.network = static_cast<NetworkKind>(static_cast<int>(p.get(ParamId::control_network)));
  c.actuation = static_cast<Actuation>(static_cast<int>(p.get(ParamId::control_actuation)));
  c.output_form = static_cast<OutputForm>(static_cast<int>(p.get(ParamId::control_output_form)));
  c.tick_rate_hz = static_cast<std::int32_t>(p.get(ParamId::control_tick_rate_hz));
  const double dt_s = 1.0 / static_cast<double>(c.tick_rate_hz);

  const NetworkDef& net = network_def(c.network);
  c.sensor_count = net.sensor_count;
  for (int i = 0; i < net.sensor_count; ++i) {
    const SensorNeuronDef& d = net.sensors[i];
    double theta = value(p, d.theta);
    if (d.has_theta_offset) theta += value(p, d.theta_offset);
    c.sensors[i].input = d.input;
    c.sensors[i].theta = to_q16(theta);
    c.sensors[i].alpha_signed = to_q16(static_cast<double>(d.sign) * value(p, d.alpha));
  }

  c.leaky_count = net.leaky_count;
  c.leaky_first_slot = net.leaky_count > 0 ? net.leaky[0].slot : static_cast<std::uint8_t>(kSlotEM);
  std::uint8_t next_synapse = 0;
  for (int i = 0; i < net.leaky_count; ++i) {
    const LeakyNeuronDef& d = net.leaky[i];
    LeakyNeuronConfig& n = c.leaky[i];
    n.theta = to_q16(value(p, d.theta));
    n.k_q31 = double_to_fixed(leak_k(dt_s, value(p, d.tau)), 31);  // k < 1: fits (saturates at 1)
    const bool relative = d.is_motor && c.output_form == OutputForm::relative_to_rest;
    n.u_rest = relative ? logistic_q16(-n.theta) : 0;  // eq.3.4 at y = 0
    const std::uint8_t first_synapse = next_synapse;
    for (int s = 0; s < net.synapse_count; ++s) {
      const SynapseDef& sd = net.synapses[s];
      if (sd.target != d.slot) continue;
      c.synapses[next_synapse].source = sd.source;
      c.synapses[next_synapse].weight = to_q16(static_cast<double>(sd.sign) * value(p, sd.weight));
      ++next_synapse;
    }
    n.synapse_count = static_cast<std::uint8_t>(next_synapse - first_synapse);
  }
  c.synapse_count = next_synapse;

  const double m = value(p, ParamId::motor_amplifier_m);
  for (int j = 0; j < kJointCount; ++j) {
    JointActuation& a = c.joints[j];
    const bool reversed = p.get(kMotorReversed[j]) != 0.0f;
    const double s_e = reversed ? -1.0 : 1.0;  // eq.3.5: S_E = +1, S_F = -1 by default
    const double s_f = -s_e;
    const DirectDriveDef& dd = net.drive[j];
    const double ratio = dd.has_gain_ratio ? value(p, dd.gain_ratio) : 1.0;
    a.gain_e_mv_q8 = double_to_fixed(1000.0 * m * value(p, dd.gain_e) * ratio * s_e, 8);
    a.gain_f_mv_q8 = double_to_fixed(1000.0 * m * value(p, dd.gain_f) * ratio * s_f, 8);

    const MuscleIds& mi = is_knee(j) ? kKneeMuscle : kHipMuscle;
    a.alpha = to_q16(value(p, mi.alpha));
    a.beta = to_q16(value(p, mi.beta));
    a.gamma = to_q16(value(p, mi.gamma));
    a.l0_deg = to_q16(value(p, mi.l0));
    const double ra = value(p, mi.ra), n = value(p, mi.n), k2 = value(p, mi.k2);
    const double k3 = value(p, mi.k3), kf = value(p, mi.kf), delta = value(p, mi.delta);
    const double deg = kPi / 180.0;
    // eq.4.12: V = Ra K/(n k2) (L - phi) - (Ra (delta - kf)/(n k2) - n k3) dphi/dt, with
    // phi in rad; here (L - phi) in deg and dphi/dt in deg/s, hence the pi/180.
    a.ks = to_q16(ra / (n * k2) * deg);
    a.kd_q24 = double_to_fixed((ra * (delta - kf) / (n * k2) - n * k3) * deg, 24);
    a.polarity = static_cast<std::int8_t>(reversed ? -1 : 1);
    a.limit_mv = static_cast<std::int32_t>(value(p, kVoltageLimit[j]) * 1000.0 + 0.5);

    const bool pot_reversed = p.get(kCalReversed[j]) != 0.0f;
    const double gain = value(p, kCalGain[j]);
    // reversed: angle = offset + gain (4095 - c) = (offset + 4095 gain) - gain c
    c.joint_cal[j].offset_deg = to_q16(value(p, kCalOffset[j]) + (pot_reversed ? 4095.0 * gain : 0.0));
    c.joint_cal[j].gain_q24 = double_to_fixed(pot_reversed ? -gain : gain, 24);
  }

  c.piezo_offset_v[0] = to_q16(value(p, ParamId::cal_piezo_left_offset_v));
  c.piezo_offset_v[1] = to_q16(value(p, ParamId::cal_piezo_right_offset_v));
  c.piezo_gain_q24[0] = double_to_fixed(value(p, ParamId::cal_piezo_left_gain_v_per_count), 24);
  c.piezo_gain_q24[1] = double_to_fixed(value(p, ParamId::cal_piezo_right_gain_v_per_count), 24);
  c.supply_gain_q24 = double_to_fixed(value(p, ParamId::cal_supply_gain_v_per_count), 24);
  const auto rail_margin = static_cast<std::int32_t>(p.get(ParamId::cal_rail_margin_counts));
  c.rail_valid_first = rail_margin + 1;
  c.rail_valid_span = static_cast<std::uint32_t>(4095 - 2 * rail_margin - 1);
  c.rail_high = 4095 - rail_margin;
  c.piezo_stuck_ticks = static_cast<std::uint32_t>(p.get(ParamId::safety_piezo_stuck_ticks));
  c.supply_undervoltage_v = to_q16(value(p, ParamId::safety_supply_undervoltage_v));

  c.velocity_k_q24 = double_to_fixed(leak_k(dt_s, value(p, ParamId::joint_velocity_tau_s)), 24);
  c.boom_mps_per_count_q16 = to_q16(2.0 * kPi * value(p, ParamId::boom_length_m) /
                                    value(p, ParamId::boom_counts_per_rev) * static_cast<double>(c.tick_rate_hz));
  c.boom_k_q31 = double_to_fixed(leak_k(dt_s, value(p, ParamId::boom_speed_tau_s)), 31);

  c.config_fault_bits = 0;
  if (c.network == NetworkKind::runbot && priority_rule_violations(p) != 0) {
    c.config_fault_bits |= kFaultPriorityRules;
  }
  return c;
}

}  // namespace runbot::core
