#include "core/parameters.hpp"

namespace runbot::core {

namespace {
constexpr float kFloatMax = 3.402823466e38f;

float value_of(const float* values, ParamId id) { return values[param_index(id)]; }

bool is_whole(float v) {
  // v is in range here (|v| <= 1e6), so the cast cannot overflow
  return static_cast<float>(static_cast<std::int64_t>(v)) == v;
}
}  // namespace

const char* set_status_name(SetStatus s) {
  switch (s) {
    case SetStatus::ok: return "ok";
    case SetStatus::unknown_id: return "unknown parameter";
    case SetStatus::out_of_range: return "out of range";
    case SetStatus::not_integer: return "not a whole number";
    case SetStatus::not_live_while_armed: return "cannot change while armed";
    case SetStatus::not_finite: return "not a finite number";
    case SetStatus::cross_rule: return "breaks a rule between parameters";
  }
  return "unknown status";
}

ParamSet::ParamSet() { reset_to_defaults(); }

void ParamSet::reset_to_defaults() {
  for (int i = 0; i < kParamCount; ++i) values_[i] = kParamTable[i].default_value;
}

float ParamSet::get(ParamId id) const {
  if (!is_valid_param_id(static_cast<std::uint32_t>(id))) return 0.0f;
  return values_[param_index(id)];
}

SetStatus ParamSet::set(ParamId id, float value, bool armed) {
  if (!is_valid_param_id(static_cast<std::uint32_t>(id))) return SetStatus::unknown_id;
  const ParamInfo& info = param_info(id);
  if (!(value == value) || value > kFloatMax || value < -kFloatMax) return SetStatus::not_finite;
  if (value < info.min || value > info.max) return SetStatus::out_of_range;
  if (info.type != ParamType::real && !is_whole(value)) return SetStatus::not_integer;
  if (armed && !info.live) return SetStatus::not_live_while_armed;
  float candidate[kParamCount];
  for (int i = 0; i < kParamCount; ++i) candidate[i] = values_[i];
  candidate[param_index(id)] = value;
  if (cross_rule_broken(candidate) != 0) return SetStatus::cross_rule;
  values_[param_index(id)] = value;
  return SetStatus::ok;
}

SetStatus ParamSet::set(const char* name, float value, bool armed) {
  const ParamInfo* info = find_param(name);
  if (info == nullptr) return SetStatus::unknown_id;
  return set(info->id, value, armed);
}

float effective_param(const ParamSet& params, ParamId id) {
  if (id == ParamId::hip_theta_fs_deg && params.get(ParamId::hip_eq41_symmetric) != 0.0f) {
    return 180.0f - params.get(ParamId::hip_theta_es_deg);  // eq.4.1
  }
  return params.get(id);
}

int cross_rule_broken(const float* v) {
  const float hip_es = value_of(v, ParamId::hip_theta_es_deg);
  const float hip_fs = value_of(v, ParamId::hip_eq41_symmetric) != 0.0f
                           ? 180.0f - hip_es  // eq.4.1
                           : value_of(v, ParamId::hip_theta_fs_deg);
  if (!(hip_fs < hip_es)) return 1;
  if (!(value_of(v, ParamId::knee_theta_fs_deg) < value_of(v, ParamId::knee_theta_es_deg))) return 2;
  if (!(value_of(v, ParamId::early_hip_theta_fs_deg) < value_of(v, ParamId::early_hip_theta_es_deg))) return 3;
  if (!(value_of(v, ParamId::early_knee_theta_fs_deg) < value_of(v, ParamId::early_knee_theta_es_deg))) return 4;
  if (!(value_of(v, ParamId::learn_eta_min) <= value_of(v, ParamId::learn_eta_max))) return 5;
  return 0;
}

std::uint32_t priority_rule_violations(const ParamSet& p) {
  // section 3.3.1: angle sensors > stretch receptors > ground contact, each by Theta_M + 4
  const float margin = p.get(ParamId::motor_theta_m) + 4.0f;
  const float w_gm = p.get(ParamId::weight_w_gm);
  const float w_am = p.get(ParamId::weight_w_am);
  const float w_sm = p.get(ParamId::weight_w_sm);
  std::uint32_t bits = 0;
  if (!(w_gm >= margin)) bits |= 1u;
  if (!(w_am - w_gm >= margin)) bits |= 2u;
  if (!(w_sm - w_am - w_gm >= margin)) bits |= 4u;
  return bits;
}

}  // namespace runbot::core
