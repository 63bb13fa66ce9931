// The current value of every parameter of the table, validated on set. Lives in the main
// loop (the protocol's set/get, the learner, the flash store); the ISR never reads it, it
// runs on the ControllerConfig compiled from it.
#pragma once

#include <cstdint>

#include "core/parameter_table.hpp"

namespace runbot::core {

// Why a set was refused (the protocol sends the numeric value; keep the numbers).
enum class SetStatus : std::uint8_t {
  ok = 0,
  unknown_id = 1,            // no parameter has this id
  out_of_range = 2,          // below min or above max (G_M,h above 3.45 lands here)
  not_integer = 3,           // integer/choice/boolean parameter given a fractional value
  not_live_while_armed = 4,  // parameter may only change while the motors are disarmed
  not_finite = 5,            // NaN or +-inf
  cross_rule = 6,            // breaks a rule between parameters (see cross_rule_broken)
};

const char* set_status_name(SetStatus s);

class ParamSet {
 public:
  ParamSet();  // every value at its default

  float get(ParamId id) const;  // unknown id: 0
  // Refused sets change nothing. armed = the motors are enabled (walking).
  SetStatus set(ParamId id, float value, bool armed);
  // Same, by the dotted name (unknown_id if no such name).
  SetStatus set(const char* name, float value, bool armed);
  void reset_to_defaults();

  // Raw access for the parameter store: all values in id order.
  const float* values() const { return values_; }

 private:
  float values_[kParamCount];
};

// The effective value of a parameter as the controller uses it (eq.4.1 replaces
// hip.theta_fs_deg by 180 - hip.theta_es_deg when hip.eq41_symmetric = 1). Shared with the
// float reference so both read the parameters the same way.
float effective_param(const ParamSet& params, ParamId id);

// The rules between parameters that a set must keep (refused with SetStatus::cross_rule):
//   for each network and joint type: Theta_FS < Theta_ES (with eq.4.1 on, the derived hip
//   Theta_FS = 180 - Theta_ES too), so the two reflexes of a joint never fight over the same
//   angle; learn.eta_min <= learn.eta_max.
// Returns the number of the first broken rule (1-based) or 0.
int cross_rule_broken(const float* values);

// The priority rules of section 3.3.1 (RunBot network) are NOT refused, they are reported:
// a configuration that breaks them is a legitimate experiment (e.g. Theta_M = 5 with the
// thesis weights, see docs/controller.md), but telemetry shows it (fault bit) and the host
// warns. Bit i set = rule i+1 broken:
//   rule 1: W_GM >= Theta_M + 4
//   rule 2: W_AM - W_GM >= Theta_M + 4
//   rule 3: W_SM - W_AM - W_GM >= Theta_M + 4
std::uint32_t priority_rule_violations(const ParamSet& params);

}  // namespace runbot::core
