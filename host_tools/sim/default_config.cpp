// Plant and controller defaults that walk, per robot. The controller values are set here
// through ParamSet::set so the simulator walks whatever the table's defaults are; the
// numbers and why they were chosen are in docs/simulator-model.md (the lead moves them
// into firmware/core/parameter_table.hpp).
#include "sim/simulation.hpp"

namespace runbot::sim {
namespace {

void set_or_keep(core::ParamSet& p, core::ParamId id, float value) {
  // a refused value keeps the table's default (the run still starts; tests catch it)
  (void)p.set(id, value, false);
}

bool early_network(const core::ParamSet& p) {
  return p.get(core::ParamId::control_network) > 0.5f;
}

}  // namespace

bool set_theta_es_hip(core::ParamSet& params, float theta_es_deg) {
  const core::ParamId id =
      early_network(params) ? core::ParamId::early_hip_theta_es_deg : core::ParamId::hip_theta_es_deg;
  return params.set(id, theta_es_deg, false) == core::SetStatus::ok;
}

bool set_gain_hip(core::ParamSet& params, float gain) {
  using core::ParamId;
  using core::SetStatus;
  if (!early_network(params)) return params.set(ParamId::hip_gain, gain, false) == SetStatus::ok;
  const float knee = 0.9f * gain;  // table 2.6: G_M,k = 0.9 G_M,h
  bool ok = params.set(ParamId::early_hip_g_em, gain, false) == SetStatus::ok;
  ok = params.set(ParamId::early_hip_g_fm, gain, false) == SetStatus::ok && ok;
  ok = params.set(ParamId::early_knee_g_em, knee, false) == SetStatus::ok && ok;
  ok = params.set(ParamId::early_knee_g_fm, knee, false) == SetStatus::ok && ok;
  return ok;
}

SimConfig default_config(Robot robot) {
  SimConfig c;
  c.robot = robot;
  c.plant = plant_defaults(robot);
  using core::ParamId;
  if (robot == Robot::runbot) {
    set_or_keep(c.params, ParamId::control_network, 0.0f);
    set_or_keep(c.params, ParamId::control_output_form, 1.0f);  // idle motor neurons drive 0 V
    set_theta_es_hip(c.params, 135.0f);
    set_gain_hip(c.params, 3.0f);
  } else {
    // The ch. 2 walking experiments' values, table 2.4 (hip 115 / 70 deg, g 2; knee 180 / 100
    // deg, g 1.8 = 0.9 x 2): the parameter table's early.* defaults, set here explicitly so
    // the robot walks whatever the table says.
    set_or_keep(c.params, ParamId::control_network, 1.0f);
    set_or_keep(c.params, ParamId::control_output_form, 1.0f);
    set_or_keep(c.params, ParamId::early_hip_theta_fs_deg, 70.0f);
    set_or_keep(c.params, ParamId::early_knee_theta_es_deg, 180.0f);
    set_or_keep(c.params, ParamId::early_knee_theta_fs_deg, 100.0f);
    set_theta_es_hip(c.params, 115.0f);
    set_gain_hip(c.params, 2.0f);
  }
  return c;
}

}  // namespace runbot::sim
